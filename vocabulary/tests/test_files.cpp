#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/files.h"

#include "file_size_limit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace sb {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const char* name) {
  fs::path d = fs::temp_directory_path() / (std::string("sb_files_") + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Files, AtomicWriteReplacesAndLeavesNoTemporary) {
  fs::path d = freshDir("replace");
  writeFileAtomically(d / "a.json", std::string_view("{\"x\": 1}"));
  writeFileAtomically(d / "a.json", std::string_view("{\"x\": 2}"));
  EXPECT_EQ(slurp(d / "a.json"), "{\"x\": 2}");
  EXPECT_EQ(readJsonObjectFile(d / "a.json", "a test")["x"], 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(Files, AFailedWriterKeepsTheOldFile) {
  fs::path d = freshDir("fail");
  writeFileAtomically(d / "a.txt", std::string_view("old"));
  EXPECT_THROW(writeFileAtomically(d / "a.txt",
                                   [](const fs::path& tmp) {
                                     std::ofstream(tmp) << "half";
                                     throw std::runtime_error("disk full");
                                   }),
               std::runtime_error);
  EXPECT_EQ(slurp(d / "a.txt"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

// A full disk in the middle of a write: the error names the file and says why, the old file is still
// whole, and no temporary is left beside it.
TEST(Files, AWriteThatRunsOutOfSpaceSaysWhyAndKeepsTheOldFile) {
  fs::path d = freshDir("full");
  writeFileAtomically(d / "report.json", std::string_view("{\"scenarios\": 1}"));
  const std::string bigger(64 * 1024, 'x');
  try {
    const test::FileSizeLimit full(16 * 1024);
    writeFileAtomically(d / "report.json", bigger);
    FAIL() << "a write past the file size limit succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((d / "report.json").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(d / "report.json"), "{\"scenarios\": 1}");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(Files, ReadErrorsNameTheFile) {
  fs::path d = freshDir("read");
  try {
    readJsonObjectFile(d / "missing.json", "a report");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().items().at(0).file, (d / "missing.json").string());
  }
  writeFileAtomically(d / "list.json", std::string_view("[1]"));
  EXPECT_THROW(readJsonObjectFile(d / "list.json", "a report"), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace sb
