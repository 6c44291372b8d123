// Format-recognising archive readers and their epoch-ordered merge (see archive.hpp).
#include "argus/io/archive.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <streambuf>

#include "argus/io/ccsds.hpp"
#include "argus/io/state_jsonl.hpp"

namespace argus::io {

std::string_view to_string(ArchiveFormat format) {
  switch (format) {
    case ArchiveFormat::Tle:
      return "TLE";
    case ArchiveFormat::StateJsonl:
      return "state JSON Lines";
    case ArchiveFormat::CcsdsKvn:
      return "CCSDS KVN";
    case ArchiveFormat::CcsdsXml:
      break;
  }
  return "CCSDS XML";
}

namespace {

constexpr astro::Epoch kBeforeEverything =
    astro::Epoch::from_tai_ns(std::numeric_limits<std::int64_t>::min());

// Serves the lines read while recognising the format, then the rest of the source stream, so
// that recognition needs no seek (the input may be a pipe).
class PrefixedStreambuf : public std::streambuf {
 public:
  PrefixedStreambuf(std::string prefix, std::streambuf* source)
      : prefix_(std::move(prefix)), source_(source) {
    setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
  }
  std::streambuf* source() const { return source_; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    const std::streamsize n = source_->sgetn(buffer_, sizeof buffer_);
    if (n <= 0) return traits_type::eof();
    setg(buffer_, buffer_, buffer_ + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::string prefix_;
  std::streambuf* source_;
  char buffer_[1 << 16];
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool is_tle_line1(std::string_view line) {
  return starts_with(line, "1 ") && trim(line).size() >= 68;
}

class FileArchive : public ArchiveReader {
 public:
  FileArchive(ArchiveFormat format, std::string name, std::unique_ptr<std::istream> owned,
              std::unique_ptr<PrefixedStreambuf> buffer)
      : ArchiveReader(format, std::move(name)),
        owned_(std::move(owned)),
        buffer_(std::move(buffer)),
        stream_(buffer_.get()) {
    switch (format) {
      case ArchiveFormat::Tle:
        tle_ = std::make_unique<TleReader>(stream_);
        break;
      case ArchiveFormat::StateJsonl:
        jsonl_ = std::make_unique<StateJsonlReader>(stream_);
        break;
      case ArchiveFormat::CcsdsKvn:
      case ArchiveFormat::CcsdsXml:
        load_ccsds();
        break;
    }
  }

  std::optional<ArchiveItem> next() override {
    if (tle_) return next_tle();
    if (jsonl_) return next_jsonl();
    if (next_ccsds_ < ccsds_items_.size()) return std::move(ccsds_items_[next_ccsds_++]);
    return std::nullopt;
  }

  std::uint64_t bytes_consumed() const override {
    const auto position = buffer_->source()->pubseekoff(0, std::ios::cur, std::ios::in);
    return position < 0 ? 0 : static_cast<std::uint64_t>(position);
  }

 private:
  std::string origin(std::size_t line) const { return name() + ":" + std::to_string(line); }

  ArchiveItem accepted(StateRecord record, std::size_t line) {
    last_epoch_ = record.state.epoch;
    return {std::move(record), origin(line), last_epoch_};
  }
  ArchiveItem accepted(Tle tle, std::size_t line) {
    last_epoch_ = tle.epoch();
    return {std::move(tle), origin(line), last_epoch_};
  }
  ArchiveItem rejected(const ParseError& error, std::size_t line) const {
    return {error, origin(line), last_epoch_};
  }

  std::optional<ArchiveItem> next_tle() {
    auto item = tle_->next();
    if (!item) return std::nullopt;
    if (auto* tle = std::get_if<Tle>(&*item)) {
      const std::size_t line = tle->line_number;
      try {
        return accepted(std::move(*tle), line);
      } catch (const astro::TimeError& e) {
        return rejected(ParseError("tle-field", "epoch", e.what()), line);
      }
    }
    const auto& bad = std::get<TleReader::Rejected>(*item);
    return rejected(bad.error, bad.line_number);
  }

  std::optional<ArchiveItem> next_jsonl() {
    auto item = jsonl_->next();
    if (!item) return std::nullopt;
    if (auto* record = std::get_if<StateRecord>(&item->value)) {
      return accepted(std::move(*record), item->line_number);
    }
    return rejected(std::get<StateJsonlReader::Rejected>(item->value).error, item->line_number);
  }

  void load_ccsds() {
    std::ostringstream text;
    text << stream_.rdbuf();
    const std::string document = text.str();
    try {
      for (const OdmMessage& message : parse_odm_document(document)) {
        if (const auto* opm = std::get_if<OpmMessage>(&message)) {
          ccsds_items_.push_back(accepted(to_state_record(*opm), opm->epoch_line));
        } else if (const auto* omm = std::get_if<OmmMessage>(&message)) {
          ccsds_items_.push_back(accepted(to_tle(*omm), omm->epoch_line));
        } else {
          const auto& oem = std::get<OemMessage>(message);
          std::vector<StateRecord> records = to_state_records(oem);
          std::size_t k = 0;
          for (const OemEphemeris& segment : oem.segments) {
            for (const std::size_t line : segment.state_lines) {
              ccsds_items_.push_back(accepted(std::move(records[k++]), line));
            }
          }
        }
      }
    } catch (const CcsdsError& e) {
      ccsds_items_.push_back(rejected(e, e.line_number()));
    } catch (const ParseError& e) {
      ccsds_items_.push_back(rejected(e, 0));
    }
  }

  std::unique_ptr<std::istream> owned_;
  std::unique_ptr<PrefixedStreambuf> buffer_;
  std::istream stream_;
  std::unique_ptr<TleReader> tle_;
  std::unique_ptr<StateJsonlReader> jsonl_;
  std::vector<ArchiveItem> ccsds_items_;
  std::size_t next_ccsds_ = 0;
  astro::Epoch last_epoch_ = kBeforeEverything;
};

std::unique_ptr<ArchiveReader> open_stream(std::istream& in, std::unique_ptr<std::istream> owned,
                                           std::string name) {
  std::string prefix;
  std::string line;
  std::size_t line_number = 0;
  std::optional<ArchiveFormat> format;
  std::size_t meaningful = 0;
  std::string first;
  std::size_t first_line = 0;
  while (!format && std::getline(in, line)) {
    ++line_number;
    prefix += line;
    prefix += '\n';
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    ++meaningful;
    if (meaningful == 1) {
      first = std::string(t);
      first_line = line_number;
      // A UTF-8 byte order mark before an XML declaration.
      std::string_view u = t;
      if (starts_with(u, "\xEF\xBB\xBF")) u.remove_prefix(3);
      if (!u.empty() && u.front() == '<') {
        format = ArchiveFormat::CcsdsXml;
      } else if (starts_with(u, "CCSDS_OPM_VERS") || starts_with(u, "CCSDS_OMM_VERS") ||
                 starts_with(u, "CCSDS_OEM_VERS")) {
        format = ArchiveFormat::CcsdsKvn;
      } else if (u.front() == '{') {
        format = ArchiveFormat::StateJsonl;
      } else if (is_tle_line1(line)) {
        format = ArchiveFormat::Tle;
      }
      continue;
    }
    // A name line, then a TLE line 1: a three-line set.
    if (is_tle_line1(line)) {
      format = ArchiveFormat::Tle;
      continue;
    }
    break;
  }
  if (!format) {
    if (meaningful == 0) {
      // An empty file reads as an empty TLE file: nothing to replay, and no error.
      format = ArchiveFormat::Tle;
    } else {
      throw ParseError("unknown-format", "",
                       name + ":" + std::to_string(first_line) +
                           ": not TLE, CCSDS (KVN or XML) or state JSON Lines: \"" +
                           first.substr(0, 40) + "\"");
    }
  }
  auto buffer = std::make_unique<PrefixedStreambuf>(std::move(prefix), in.rdbuf());
  return std::make_unique<FileArchive>(*format, std::move(name), std::move(owned),
                                       std::move(buffer));
}

}  // namespace

std::unique_ptr<ArchiveReader> open_archive(const std::string& path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw std::runtime_error("cannot open " + path);
  std::istream& in = *file;
  return open_stream(in, std::move(file), path);
}

std::unique_ptr<ArchiveReader> open_archive(std::istream& in, std::string name) {
  return open_stream(in, nullptr, std::move(name));
}

namespace {
// Heap order: the smallest epoch on top; equal epochs by reader index.
bool later(const ArchiveItem& a, std::size_t reader_a, const ArchiveItem& b, std::size_t reader_b) {
  if (a.epoch != b.epoch) return b.epoch < a.epoch;
  return reader_a > reader_b;
}
}  // namespace

ArchiveMerger::ArchiveMerger(std::vector<std::unique_ptr<ArchiveReader>> readers)
    : readers_(std::move(readers)) {
  heap_.reserve(readers_.size());
  for (std::size_t i = 0; i < readers_.size(); ++i) refill(i);
}

void ArchiveMerger::refill(std::size_t reader) {
  auto item = readers_[reader]->next();
  if (!item) return;
  heap_.push_back({std::move(*item), reader});
  std::push_heap(heap_.begin(), heap_.end(), [](const Head& a, const Head& b) {
    return later(a.item, a.reader, b.item, b.reader);
  });
}

std::optional<ArchiveItem> ArchiveMerger::next() {
  if (heap_.empty()) return std::nullopt;
  std::pop_heap(heap_.begin(), heap_.end(), [](const Head& a, const Head& b) {
    return later(a.item, a.reader, b.item, b.reader);
  });
  Head head = std::move(heap_.back());
  heap_.pop_back();
  refill(head.reader);
  return std::move(head.item);
}

}  // namespace argus::io
