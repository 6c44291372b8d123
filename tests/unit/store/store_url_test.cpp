// Store URLs (DESIGN.md, CLI contract): what each form opens, and that every refusal is a
// StoreError naming the URL.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "argus/store/store.hpp"
#include "argus/testing/temp_dir.hpp"

namespace argus::store {
namespace {

namespace fs = std::filesystem;
using Backend = StoreLocation::Backend;

using argus::testing::TempDir;

// Runs the test body with `dir` as the working directory, restoring the previous one after.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& dir) : previous_(fs::current_path()) {
    fs::current_path(dir);
  }
  ~WorkingDirectory() { fs::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

std::string error_of(const std::string& url) {
  try {
    open_store(url);
  } catch (const StoreError& e) {
    return e.what();
  }
  ADD_FAILURE() << "open_store(\"" << url << "\") did not throw";
  return {};
}

TEST(StoreUrl, ParsesEveryAcceptedForm) {
  EXPECT_EQ(parse_store_url("sqlite:///var/lib/argus/argus.db").target, "/var/lib/argus/argus.db");
  EXPECT_EQ(parse_store_url("sqlite:///var/lib/argus/argus.db").backend, Backend::SQLite);
  EXPECT_EQ(parse_store_url("sqlite://data/argus.db").target, "data/argus.db");
  EXPECT_EQ(parse_store_url("SQLite://data/argus.db").target, "data/argus.db");
  EXPECT_EQ(parse_store_url("reports.db").target, "reports.db");
  EXPECT_EQ(parse_store_url("/tmp/x/reports.db").target, "/tmp/x/reports.db");
  EXPECT_EQ(parse_store_url("").target, "./argus.db");
  EXPECT_EQ(parse_store_url(":memory:").target, ":memory:");
  EXPECT_EQ(parse_store_url("sqlite://:memory:").target, ":memory:");
  const auto pg = parse_store_url("postgresql://argus@db.example/argus");
  EXPECT_EQ(pg.backend, Backend::PostgreSQL);
  EXPECT_EQ(pg.target, "postgresql://argus@db.example/argus");
  EXPECT_EQ(parse_store_url("postgres://h/db").backend, Backend::PostgreSQL);
}

TEST(StoreUrl, AbsoluteRelativeAndBarePathsOpenThoseFiles) {
  TempDir dir;
  const fs::path absolute = dir.path() / "abs.db";
  open_store("sqlite://" + absolute.string())
      ->commit({{}, {}, {io::TrackEvent{"90001", std::nullopt, "lost", "no-od", "", "test"}}});
  EXPECT_TRUE(fs::exists(absolute));
  EXPECT_EQ(open_store(absolute.string())->events(std::nullopt, 0).size(), 1u);  // bare path

  const WorkingDirectory cwd(dir.path());
  fs::create_directory("sub");
  open_store("sqlite://sub/rel.db");
  EXPECT_TRUE(fs::exists(dir.path() / "sub" / "rel.db"));
  open_store("");
  EXPECT_TRUE(fs::exists(dir.path() / "argus.db"));
}

TEST(StoreUrl, UnreachablePostgreSqlFailsAtOnceAndThePasswordStaysSecret) {
  // Port 1 on loopback refuses the connection: opening fails at once (no reconnection wait at
  // open), names the URL, and never prints the password.
  const std::string message = error_of("postgresql://argus:s3cret@127.0.0.1:1/argus");
  EXPECT_NE(message.find("postgresql://argus:***@127.0.0.1:1/argus"), std::string::npos) << message;
  EXPECT_EQ(message.find("s3cret"), std::string::npos) << message;
}

TEST(StoreUrl, UnknownSchemesAndMalformedUrlsNameTheUrl) {
  for (const std::string url :
       {"mysql://localhost/argus", "http://example/argus.db", "sqlite://", "sqlite:argus.db",
        "postgresql:argus", "sqlite://argus.db?mode=ro"}) {
    const std::string message = error_of(url);
    EXPECT_NE(message.find("'" + url + "'"), std::string::npos) << url << " -> " << message;
  }
  EXPECT_NE(error_of("mysql://localhost/argus").find("unknown scheme 'mysql://'"),
            std::string::npos);
}

TEST(StoreUrl, UnopenableFileGivesSqlitesMessageAndTheOperation) {
  TempDir dir;
  const fs::path missing = dir.path() / "no" / "such" / "dir" / "argus.db";
  const std::string message = error_of("sqlite://" + missing.string());
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_NE(message.find("open"), std::string::npos) << message;
  EXPECT_NE(message.find("unable to open database file"), std::string::npos) << message;

  // A file that is not a database at all.
  const fs::path garbage = dir.path() / "garbage.db";
  {
    std::FILE* f = std::fopen(garbage.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const std::string junk(4096, 'x');
    std::fwrite(junk.data(), 1, junk.size(), f);
    std::fclose(f);
  }
  const std::string garbage_message = error_of(garbage.string());
  EXPECT_NE(garbage_message.find("file is not a database"), std::string::npos) << garbage_message;
}

}  // namespace
}  // namespace argus::store
