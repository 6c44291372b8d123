// Archive readers: the format recognised from the content (not the file name) for TLE (two- and
// three-line), state JSON Lines, CCSDS KVN and XML; records one at a time with their file:line
// origin; rejections passed on in place; the epoch-ordered merge of several readers; the real
// ISS ephemeris slice (tests/data/iss-oem, NASA JSC) read as OEM XML.
#include "argus/io/archive.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "argus/io/ccsds.hpp"

namespace argus::io {
namespace {

using astro::Epoch;

std::string data_path(const std::string& name) {
  return std::string(ARGUS_TEST_DATA_DIR) + "/" + name;
}

std::vector<ArchiveItem> drain(ArchiveReader& reader) {
  std::vector<ArchiveItem> items;
  while (auto item = reader.next()) items.push_back(std::move(*item));
  return items;
}

// Vallado's verification set: two real sets (00005 and 06251) with their checksums.
constexpr char kTle00005a[] =
    "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753\n"
    "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667\n";
constexpr char kTle06251[] =
    "1 06251U 62025E   06176.82412014  .00008885  00000-0  12808-3 0  3985\n"
    "2 06251  58.0579  54.0425 0030035 139.1568 221.1854 15.56387291  6774\n";

TEST(Archive, RecognisesTleAndGivesLineOrigins) {
  std::istringstream in(std::string("# a comment\n\nVANGUARD 1\n") + kTle00005a + kTle06251);
  auto reader = open_archive(in, "history.txt");
  EXPECT_EQ(reader->format(), ArchiveFormat::Tle);
  const auto items = drain(*reader);
  ASSERT_EQ(items.size(), 2u);
  ASSERT_TRUE(items[0].tle());
  EXPECT_EQ(items[0].tle()->name, "VANGUARD 1");
  EXPECT_EQ(items[0].tle()->catalog_number, 5u);
  EXPECT_EQ(items[0].origin, "history.txt:4");
  EXPECT_EQ(items[0].epoch, items[0].tle()->epoch());
  EXPECT_EQ(items[1].origin, "history.txt:6");
  EXPECT_EQ(items[1].tle()->catalog_number, 6251u);
}

TEST(Archive, TleRejectionKeepsItsPlaceAndReadingGoesOn) {
  std::string bad = kTle06251;
  bad[68] = bad[68] == '5' ? '6' : '5';  // break line 1's checksum
  std::istringstream in(std::string(kTle00005a) + bad + kTle00005a);
  auto reader = open_archive(in, "f");
  const auto items = drain(*reader);
  ASSERT_EQ(items.size(), 3u);
  EXPECT_FALSE(items[0].rejected());
  ASSERT_TRUE(items[1].rejected());
  EXPECT_EQ(items[1].error()->reason(), "tle-checksum");
  EXPECT_EQ(items[1].origin, "f:3");
  EXPECT_EQ(items[1].epoch, items[0].epoch);  // the last good epoch
  EXPECT_FALSE(items[2].rejected());
}

// A stream of `sets` copies of one TLE, made on demand, counting the bytes handed out.
class EndlessTle : public std::streambuf {
 public:
  explicit EndlessTle(long long sets) : remaining_(sets) {}
  long long bytes_served() const { return served_; }

 protected:
  int_type underflow() override {
    if (remaining_ == 0) return traits_type::eof();
    --remaining_;
    chunk_ = std::string(kTle06251);
    served_ += static_cast<long long>(chunk_.size());
    setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
    return traits_type::to_int_type(chunk_[0]);
  }

 private:
  long long remaining_;
  long long served_ = 0;
  std::string chunk_;
};

TEST(Archive, TleIsStreamedNotLoaded) {
  // A 140 GB history (10^9 sets): the reader hands out the first sets after reading only what
  // they need plus its 64 KiB buffer, so memory does not grow with the file.
  EndlessTle source(1000000000LL);
  std::istream in(&source);
  auto reader = open_archive(in, "endless");
  for (int i = 0; i < 1000; ++i) {
    const auto item = reader->next();
    ASSERT_TRUE(item && item->tle());
    ASSERT_EQ(item->origin, "endless:" + std::to_string(2 * i + 1));
  }
  EXPECT_LT(source.bytes_served(), 1000LL * 140 + (1 << 17));
}

TEST(Archive, BytesConsumedTellsProgressThroughTheSource) {
  // A TLE history of 3000 sets (~420 kB): bytes_consumed grows with reading (64 KiB blocks) and
  // reaches the size at the end; that is what `argus replay` bases its ETA on.
  std::string text;
  for (int i = 0; i < 3000; ++i) text += kTle06251;
  std::istringstream in(text);
  auto reader = open_archive(in, "history");
  std::uint64_t previous = 0;
  bool grew_before_the_end = false;
  int count = 0;
  while (auto item = reader->next()) {
    ASSERT_TRUE(item->tle());
    const std::uint64_t consumed = reader->bytes_consumed();
    EXPECT_GE(consumed, previous);
    grew_before_the_end |= consumed > previous && consumed < text.size();
    previous = consumed;
    ++count;
  }
  EXPECT_EQ(count, 3000);
  EXPECT_TRUE(grew_before_the_end);
  EXPECT_EQ(reader->bytes_consumed(), text.size());
}

TEST(Archive, RecognisesStateJsonLines) {
  std::istringstream in(
      "{\"object_id\":\"90001\",\"epoch\":\"2026-03-01T12:00:00Z\",\"frame\":\"GCRF\","
      "\"position_km\":[7000,0,0],\"velocity_kms\":[0,7.5,0]}\n"
      "{\"object_id\":\"90001\",\"epoch\":\"not a date\",\"frame\":\"GCRF\","
      "\"position_km\":[7000,0,0],\"velocity_kms\":[0,7.5,0]}\n");
  auto reader = open_archive(in, "od.jsonl");
  EXPECT_EQ(reader->format(), ArchiveFormat::StateJsonl);
  const auto items = drain(*reader);
  ASSERT_EQ(items.size(), 2u);
  ASSERT_TRUE(items[0].state());
  EXPECT_EQ(items[0].state()->state.position_m[0], 7000000.0);
  EXPECT_EQ(items[0].origin, "od.jsonl:1");
  ASSERT_TRUE(items[1].rejected());
  EXPECT_EQ(items[1].error()->reason(), "bad-epoch");
  EXPECT_EQ(items[1].origin, "od.jsonl:2");
}

TEST(Archive, CcsdsKvnAndXmlFromTheirContent) {
  auto opm = open_archive(data_path("ccsds/opm_g3.kvn"));
  EXPECT_EQ(opm->format(), ArchiveFormat::CcsdsKvn);
  auto items = drain(*opm);
  ASSERT_EQ(items.size(), 1u);
  ASSERT_TRUE(items[0].state());
  EXPECT_TRUE(items[0].state()->covariance);
  EXPECT_EQ(items[0].origin, data_path("ccsds/opm_g3.kvn") + ":11");

  auto omm = open_archive(data_path("ccsds/omm_g10.xml"));
  EXPECT_EQ(omm->format(), ArchiveFormat::CcsdsXml);
  items = drain(*omm);
  ASSERT_EQ(items.size(), 1u);
  ASSERT_TRUE(items[0].tle());
  EXPECT_EQ(items[0].tle()->catalog_number, 23581u);

  // A Mars-centred OEM: one rejection naming CENTER_NAME's line, no crash, no records.
  auto mars = open_archive(data_path("ccsds/oem_g11.kvn"));
  items = drain(*mars);
  ASSERT_EQ(items.size(), 1u);
  ASSERT_TRUE(items[0].rejected());
  EXPECT_EQ(items[0].error()->reason(), ccsds_reason::kCenter);
  EXPECT_EQ(items[0].origin, data_path("ccsds/oem_g11.kvn") + ":8");
}

TEST(Archive, UnknownContentIsRefusedWithItsLine) {
  std::istringstream in("\n\nhello world\nmore\n");
  try {
    (void)open_archive(in, "x.dat");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.reason(), "unknown-format");
    EXPECT_NE(std::string(e.what()).find("x.dat:3"), std::string::npos) << e.what();
  }
}

TEST(Archive, IssEphemerisSliceReadsAsOemXml) {
  // The first 300 states of NASA JSC's ISS.OEM_J2K_EPH-12-17-21.xml (tests/data/README.md).
  const std::string path = data_path("iss-oem/ISS.OEM_J2K_EPH-12-17-21.first300.xml");
  auto reader = open_archive(path);
  EXPECT_EQ(reader->format(), ArchiveFormat::CcsdsXml);
  const auto items = drain(*reader);
  ASSERT_EQ(items.size(), 300u);
  const StateRecord& first = *items.front().state();
  EXPECT_EQ(first.object_id, "1998-067-A");
  EXPECT_EQ(first.frame, astro::Frame::EME2000);
  EXPECT_EQ(first.state.epoch, Epoch::from_utc_iso("2021-12-17T12:00:00Z"));  // 2021-351
  EXPECT_EQ(first.state.position_m[0], 6440673.0088894001);
  EXPECT_EQ(first.state.velocity_mps[2], -5840.6582481715796);
  EXPECT_EQ(items.front().origin, path + ":54");
  for (std::size_t i = 1; i < items.size(); ++i) {
    ASSERT_TRUE(items[i].state());
    // 4-minute steps and an orbit: |r| stays within the ISS's 6780 +- 30 km.
    const double r_km = items[i].state()->state.position_m.norm() * 1e-3;
    EXPECT_GT(r_km, 6750.0);
    EXPECT_LT(r_km, 6810.0);
    EXPECT_LT(items[i - 1].epoch, items[i].epoch);
  }
  EXPECT_EQ(items.back().epoch, Epoch::from_utc_iso("2021-12-18T07:56:00Z"));
}

TEST(Archive, MergeInterleavesByEpoch) {
  // Two state files whose epochs alternate, and a TLE file in between.
  auto line = [](const char* id, const char* epoch) {
    return std::string("{\"object_id\":\"") + id + "\",\"epoch\":\"" + epoch +
           "\",\"frame\":\"GCRF\",\"position_km\":[7000,0,0],\"velocity_kms\":[0,7.5,0]}\n";
  };
  std::istringstream a(line("1", "2006-06-25T00:00:00Z") + line("1", "2006-06-25T02:00:00Z") +
                       line("1", "2006-06-25T23:00:00Z"));
  std::istringstream b(line("2", "2006-06-25T01:00:00Z") + line("2", "2006-06-25T02:00:00Z"));
  std::istringstream c(kTle06251);  // epoch 2006-176.82412014 = 2006-06-25T19:46:44Z
  std::vector<std::unique_ptr<ArchiveReader>> readers;
  readers.push_back(open_archive(a, "a"));
  readers.push_back(open_archive(b, "b"));
  readers.push_back(open_archive(c, "c"));
  ArchiveMerger merger(std::move(readers));
  std::vector<std::string> origins;
  Epoch previous = Epoch::from_tai_ns(0);
  while (auto item = merger.next()) {
    EXPECT_LE(previous, item->epoch);
    previous = item->epoch;
    origins.push_back(item->origin);
  }
  // Equal epochs (02:00) keep the order of the readers.
  const std::vector<std::string> expected = {"a:1", "b:1", "a:2", "b:2", "c:1", "a:3"};
  EXPECT_EQ(origins, expected);
}

}  // namespace
}  // namespace argus::io
