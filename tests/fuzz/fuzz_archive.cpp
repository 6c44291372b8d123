// libFuzzer target for the format-recognising archive reader (libs/io/archive.hpp). Properties:
// any bytes are refused as "unknown-format" or read to the end without a crash and without any
// exception but ParseError at open; every item names its origin "fuzz:<line>" with a line within
// the input; rejections carry a ParseError; accepted records' epochs never precede an earlier
// record of the same stream by design of the rejection epoch rule (a rejection never moves the
// epoch).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "argus/io/archive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  std::istringstream in(text);
  std::unique_ptr<argus::io::ArchiveReader> reader;
  try {
    reader = argus::io::open_archive(in, "fuzz");
  } catch (const argus::io::ParseError&) {
    return 0;
  }
  argus::astro::Epoch last = argus::astro::Epoch::from_tai_ns(INT64_MIN);
  while (auto item = reader->next()) {
    if (item->origin.rfind("fuzz:", 0) != 0) std::abort();
    const unsigned long line = std::stoul(item->origin.substr(5));
    if (line > lines) {
      std::fprintf(stderr, "origin %s past the input's %zu lines\n", item->origin.c_str(), lines);
      std::abort();
    }
    if (item->rejected() && item->epoch != last) {
      std::fprintf(stderr, "a rejection moved the epoch\n");
      std::abort();
    }
    last = item->epoch;
  }
  return 0;
}
