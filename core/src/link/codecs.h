// Factories of the concrete codecs, for MakeCodec. Private to core/src/link.
#pragma once

#include <memory>

#include "pbs/core/link/codec.h"

namespace pbs::link {

std::unique_ptr<Codec> MakeNativeCodec();
std::unique_ptr<Codec> MakeLarTextCodec();

}  // namespace pbs::link
