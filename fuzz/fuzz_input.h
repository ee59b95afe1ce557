#pragma once
// For harnesses whose input is a file the loader opens by path: each input is written to
// scenes/fuzz_input.EXT in a per-process scratch tree whose models/ and the other scenes/ files
// are links into the repository's data directory, so that the relative paths a scene, suite or
// problem names (`mjcf: arm_home.xml`, `../models/...`) resolve as they do in the real tree. The
// scratch tree is removed at exit.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "sim/scene.h"

namespace omniumi::fuzz {

inline std::filesystem::path& ScratchRoot() {
  static std::filesystem::path root;
  return root;
}

inline void RemoveScratch() {
  std::error_code ec;
  if (!ScratchRoot().empty()) std::filesystem::remove_all(ScratchRoot(), ec);
}

// The path the input goes to (made once per process).
inline const std::string& InputPath(const std::string& ext) {
  namespace fs = std::filesystem;
  static const std::string path = [&] {
    const fs::path data = sim::DataDir();
    const fs::path root =
        fs::temp_directory_path() / ("omniumi-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "scenes");
    fs::create_directory_symlink(data / "models", root / "models");
    for (const auto& e : fs::directory_iterator(data / "scenes"))
      fs::create_symlink(e.path(), root / "scenes" / e.path().filename());
    ScratchRoot() = root;
    std::atexit(RemoveScratch);
    return (root / "scenes" / ("fuzz_input." + ext)).string();
  }();
  return path;
}

// Writes the input to InputPath(ext) and returns that path.
inline const std::string& WriteInput(const std::uint8_t* data, std::size_t size,
                                     const std::string& ext) {
  const std::string& path = InputPath(ext);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the scratch disk is full: not a finding, but stop
  return path;
}

}  // namespace omniumi::fuzz
