#pragma once
// Archive readers for `argus replay` and `argus detect`: one reader per input file, which
// recognises the format from the content (DESIGN.md, CLI contract) and yields records one at a
// time, and an epoch-ordered merge of several readers.
//
// Formats, recognised from the first non-blank line that is not a '#' comment:
//   '<'                               CCSDS XML: <opm>, <omm>, <oem> or an <ndm> of them
//   CCSDS_OPM_VERS / _OMM_ / _OEM_    CCSDS KVN
//   '{'                               state JSON Lines (state_jsonl.hpp)
//   "1 " + 68 more columns, or a name line followed by one: TLE (tle.hpp)
// TLE and JSON Lines are streamed line by line (bounded memory whatever the file size: a 1 GB
// history holds only the current set); CCSDS messages are read whole (they are small: the ISS
// OEMs of 15 days are 3 MB) and their records handed out one by one.
//
// Records: an OPM or OEM state becomes a StateRecord (ccsds.hpp conversions), an OMM with SGP4
// mean elements a Tle, a TLE a Tle, a JSON line a StateRecord. Each item says where it came
// from: origin "path:line" (the line of TLE line 1, of the JSON line, of the OEM data line or
// <EPOCH>, of the OPM/OMM EPOCH). What cannot be read comes as a rejected item with its
// ParseError (TleError, CcsdsError, or the JSON codec's), and reading goes on where the format
// allows it: with the next TLE set or JSON line; a CCSDS file is one message, so its first error
// ends that file.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "argus/astro/time.hpp"
#include "argus/io/errors.hpp"
#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"

namespace argus::io {

enum class ArchiveFormat { Tle, StateJsonl, CcsdsKvn, CcsdsXml };
std::string_view to_string(ArchiveFormat format);

struct ArchiveItem {
  std::variant<StateRecord, Tle, ParseError> value;  // ParseError: a rejected record
  std::string origin;                                // "path:line"
  // The record's epoch; for a rejection the epoch of the last record this reader gave before
  // it (the earliest representable epoch if none), so that a merge keeps it in place.
  astro::Epoch epoch;

  bool rejected() const { return std::holds_alternative<ParseError>(value); }
  const StateRecord* state() const { return std::get_if<StateRecord>(&value); }
  const Tle* tle() const { return std::get_if<Tle>(&value); }
  const ParseError* error() const { return std::get_if<ParseError>(&value); }
};

class ArchiveReader {
 public:
  virtual ~ArchiveReader() = default;
  // Next item, nullopt at the end of the input.
  virtual std::optional<ArchiveItem> next() = 0;
  ArchiveFormat format() const { return format_; }
  const std::string& name() const { return name_; }
  // Bytes of the source consumed so far (read ahead in 64 KiB blocks; a CCSDS message is read
  // whole at open), for progress; 0 when the source cannot tell (a pipe).
  virtual std::uint64_t bytes_consumed() const = 0;

 protected:
  ArchiveReader(ArchiveFormat format, std::string name) : format_(format), name_(std::move(name)) {}

 private:
  ArchiveFormat format_;
  std::string name_;
};

// Opens `path` and recognises its format. Throws std::runtime_error when the file cannot be
// opened, and ParseError "unknown-format" (with the line) when the content is none of the above.
std::unique_ptr<ArchiveReader> open_archive(const std::string& path);
// The same on a stream the caller keeps alive; `name` prefixes the origins.
std::unique_ptr<ArchiveReader> open_archive(std::istream& in, std::string name);

// The items of several readers in epoch order (ties: the reader given first, then file order):
// a min-heap of each reader's next item, so memory is one item per reader. Each reader must
// itself be in epoch order for the result to be (a TLE history or OD log is); an out-of-order
// record is passed on where it comes, not reordered.
class ArchiveMerger {
 public:
  explicit ArchiveMerger(std::vector<std::unique_ptr<ArchiveReader>> readers);
  std::optional<ArchiveItem> next();

 private:
  struct Head {
    ArchiveItem item;
    std::size_t reader = 0;
  };
  void refill(std::size_t reader);
  std::vector<std::unique_ptr<ArchiveReader>> readers_;
  std::vector<Head> heap_;
};

}  // namespace argus::io
