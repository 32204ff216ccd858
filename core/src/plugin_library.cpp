#include "plugin_library.h"

#define BOOST_DLL_USE_STD_FS 1
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>
#include <elf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "pbs/core/error.h"

namespace pbs::detail {
namespace {

// The ELF class, byte order and machine of this process: a library for anything else cannot load.
#if defined(__x86_64__)
constexpr std::uint16_t kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr std::uint16_t kMachine = EM_AARCH64;
#elif defined(__i386__)
constexpr std::uint16_t kMachine = EM_386;
#elif defined(__arm__)
constexpr std::uint16_t kMachine = EM_ARM;
#else
constexpr std::uint16_t kMachine = EM_NONE;  // not checked
#endif
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kData = ELFDATA2LSB;
#else
constexpr unsigned char kData = ELFDATA2MSB;
#endif
using Ehdr = std::conditional_t<sizeof(void*) == 8, Elf64_Ehdr, Elf32_Ehdr>;
using Phdr = std::conditional_t<sizeof(void*) == 8, Elf64_Phdr, Elf32_Phdr>;
constexpr unsigned char kClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;

std::string Bytes(std::uint64_t n) {
  return std::to_string(n) + " bytes";
}

}  // namespace

std::string CheckElfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read the file";
  const std::uintmax_t size = std::filesystem::file_size(path);
  Ehdr h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (in.gcount() < 4 || std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0)
    return "not an ELF file (no \\x7fELF at its start)";
  if (static_cast<std::size_t>(in.gcount()) < sizeof h)
    return "truncated: " + Bytes(size) + ", shorter than its ELF header";
  if (h.e_ident[EI_CLASS] != kClass)
    return std::string("an ELF file of ") + (h.e_ident[EI_CLASS] == ELFCLASS32 ? "32" : "64") +
           " bits, this pbs is " + (kClass == ELFCLASS32 ? "32" : "64");
  if (h.e_ident[EI_DATA] != kData) return "an ELF file of the other byte order";
  if (h.e_type != ET_DYN)
    return "an ELF file that is not a shared library (type " + std::to_string(h.e_type) + ")";
  if (kMachine != EM_NONE && h.e_machine != kMachine)
    return "an ELF file for another machine (e_machine " + std::to_string(h.e_machine) +
           ", this pbs runs on " + std::to_string(kMachine) + ")";
  if (h.e_phentsize != sizeof(Phdr) || h.e_phnum == 0)
    return "an ELF file without program headers the loader can read";
  const std::uint64_t ph_end =
      static_cast<std::uint64_t>(h.e_phoff) + std::uint64_t{h.e_phnum} * h.e_phentsize;
  if (ph_end > size)
    return "truncated: " + Bytes(size) + ", its program headers end at " + Bytes(ph_end);
  std::vector<Phdr> ph(h.e_phnum);
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  in.read(reinterpret_cast<char*>(ph.data()),
          static_cast<std::streamsize>(ph.size() * sizeof(Phdr)));
  if (!in) return "cannot read its program headers";
  // The loader maps each PT_LOAD segment's file bytes; reading a page past the end of the file
  // through such a mapping is SIGBUS, which no handler in the host could recover from.
  for (std::size_t i = 0; i < ph.size(); ++i) {
    if (ph[i].p_type != PT_LOAD && ph[i].p_type != PT_DYNAMIC) continue;
    const std::uint64_t end = static_cast<std::uint64_t>(ph[i].p_offset) + ph[i].p_filesz;
    if (end > size)
      return "truncated: " + Bytes(size) + ", its segment " + std::to_string(i) + " ends at " +
             Bytes(end);
  }
  if (h.e_shoff != 0) {
    const std::uint64_t sh_end =
        static_cast<std::uint64_t>(h.e_shoff) + std::uint64_t{h.e_shnum} * h.e_shentsize;
    if (sh_end > size)
      return "truncated: " + Bytes(size) + ", its section headers end at " + Bytes(sh_end);
  }
  return "";
}

OpenLibrary OpenPluginLibrary(const std::string& plugin, const std::string& path) {
  const std::string who = "plugin '" + plugin + "' (" + path + ")";
  std::error_code fs_error;
  if (!std::filesystem::exists(path, fs_error)) throw Error(who + ": library file not found");
  if (!std::filesystem::is_regular_file(path, fs_error)) throw Error(who + ": not a regular file");
  if (const std::string why = CheckElfFile(path); !why.empty())
    throw Error(who + ": cannot load library: " + why);
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(path, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec || !lib->is_loaded()) {
    // Boost.DLL clears dlerror(); ask the loader once more for the reason a person can act on.
    std::string why = ec.message();
    if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      dlclose(h);
    } else if (const char* e = dlerror()) {
      why = e;
    }
    throw Error(who + ": cannot load library: " + why);
  }
  if (!lib->has(PBS_PLUGIN_ENTRY_SYMBOL)) {
    throw Error(who + ": no entry point '" PBS_PLUGIN_ENTRY_SYMBOL
                      "' (was the plugin registered with PBS_REGISTER_PLUGIN?)");
  }
  auto& fn = lib->get<const sdk::PluginEntry*()>(PBS_PLUGIN_ENTRY_SYMBOL);
  const sdk::PluginEntry* entry = nullptr;
  try {
    entry = fn();
  } catch (...) {
    throw Error(who + ": its entry point threw");
  }
  if (!entry) throw Error(who + ": entry point returned nothing");
  return {std::shared_ptr<void>(lib, lib.get()), entry};
}

}  // namespace pbs::detail
