// Seeded random and mutated datagrams into every decoder: nothing crashes or hangs, and every
// buffer is either decoded or refused with a reason (counted). The libFuzzer targets in
// tests/fuzz/ do the same, open-ended, under clang with sanitizers.
#include <random>

#include "core/link_test_util.h"
#include "pbs/core/link/codec.h"
#include "test_util.h"

namespace pbs::link {
namespace {

struct Tally {
  std::array<std::uint64_t, static_cast<std::size_t>(DropReason::kCount)> by_reason{};
  std::uint64_t total = 0;
  void Add(DecodeResult r) {
    ASSERT_LT(static_cast<std::size_t>(r.reason), by_reason.size());
    ++by_reason[static_cast<std::size_t>(r.reason)];
    ++total;
  }
};

void Feed(const Codec& codec, const std::vector<std::uint8_t>& b, Tally& t) {
  RobotReport r;
  RobotCommand c;
  PidMessage m;
  t.Add(codec.DecodeReport(b, r));
  t.Add(codec.DecodeCommand(b, c));
  t.Add(codec.DecodePid(b, PidDirection::kToRobot, m));
  t.Add(codec.DecodePid(b, PidDirection::kFromRobot, m));
}

std::vector<std::vector<std::uint8_t>> Seeds(const Codec& codec) {
  std::vector<std::vector<std::uint8_t>> seeds(4);
  codec.EncodeReport(test::SampleReport(), seeds[0]);
  RobotCommand c;
  c.command.skill_id = 3;
  c.command.args = {1, 2, 1, 0.5, 0.5, 0, 0};
  codec.EncodeCommand(c, seeds[1]);
  PidMessage m;
  m.type = PidMessage::Type::kSet;
  m.skill = 2;
  codec.EncodePid(m, seeds[2]);
  m.type = PidMessage::Type::kGains;
  codec.EncodePid(m, seeds[3]);
  return seeds;
}

class RandomBytes : public ::testing::TestWithParam<const char*> {};

INSTANTIATE_TEST_SUITE_P(Codecs, RandomBytes, ::testing::Values("native", "lar-text"),
                         [](const auto& info) {
                           return std::string(info.param) == "native" ? "native" : "lar_text";
                         });

TEST_P(RandomBytes, HundredThousandBuffersAreDecodedOrRefusedWithAReason) {
  const auto codec = MakeCodec(GetParam());
  const auto seeds = Seeds(*codec);
  std::mt19937_64 rng(20260613);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string alphabet = "[],;-.0123456789 eEanif'";
  Tally t;
  std::vector<std::uint8_t> b;
  constexpr int kBuffers = 100000;
  for (int i = 0; i < kBuffers; ++i) {
    const int kind = i % 4;
    if (kind == 0) {  // pure noise, any length up to past the maximum
      b.resize(std::uniform_int_distribution<std::size_t>(0, 1100)(rng));
      for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    } else if (kind == 1) {  // noise from the text alphabet
      b.resize(std::uniform_int_distribution<std::size_t>(0, 300)(rng));
      for (auto& x : b)
        x = static_cast<std::uint8_t>(
            alphabet[static_cast<std::size_t>(byte(rng)) % alphabet.size()]);
    } else {  // a valid message with a few bytes changed, inserted or cut
      b = seeds[static_cast<std::size_t>(byte(rng)) % seeds.size()];
      const int edits = 1 + byte(rng) % 4;
      for (int e = 0; e < edits && !b.empty(); ++e) {
        const std::size_t at = static_cast<std::size_t>(byte(rng) * 7919) % b.size();
        switch (byte(rng) % 4) {
          case 0:
            b[at] = static_cast<std::uint8_t>(byte(rng));
            break;
          case 1:
            b[at] = static_cast<std::uint8_t>(alphabet[at % alphabet.size()]);
            break;
          case 2:
            b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), b[at]);
            break;
          default:
            b.resize(at);
            break;
        }
      }
    }
    Feed(*codec, b, t);
  }
  EXPECT_EQ(t.total, 4u * kBuffers);
  const std::uint64_t decoded = t.by_reason[0];
  EXPECT_LT(decoded, t.total);  // most are refused...
  EXPECT_GT(t.total - decoded, t.total / 2);
  EXPECT_GT(t.by_reason[static_cast<std::size_t>(DropReason::kTruncated)], 0u);
  // ...and for what each format can say, the refusals are spread over several reasons.
  int reasons_seen = 0;
  for (std::size_t i = 1; i < t.by_reason.size(); ++i) reasons_seen += t.by_reason[i] > 0;
  EXPECT_GE(reasons_seen, 5);
}

}  // namespace
}  // namespace pbs::link
