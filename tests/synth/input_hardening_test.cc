// The shared mechanisms every reader and writer goes through: messages that
// quote any bytes on one short line, one bounded JSON reader, one number
// rule for tables, bounded file reads, CSV quoting, and output files whose
// temporaries cannot be prepared by anyone else.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/decimal_number.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "synth/io/atomic_file.h"
#include "synth/io/csv_table.h"
#include "synth/io/json_csv.h"

namespace synth {
namespace {

namespace fs = std::filesystem;

TEST(Printable, EscapesControlBytesAndBytesThatAreNotUtf8) {
  EXPECT_EQ(printable(std::string("a\nb\rc\td\0e", 9)), "a\\nb\\rc\\td\\0e");
  EXPECT_EQ(printable("M\xFCller"), "M\\xFCller");      // Latin-1 ü
  EXPECT_EQ(printable("M\xC3\xBCller"), "M\xC3\xBCller");  // UTF-8 ü stays
  EXPECT_EQ(printable("\x7F"), "\\x7F");
}

TEST(Printable, CutsALongTextAtACharacterBoundaryAndSaysHowLongItWas) {
  const std::string value(10'000'000, 'x');
  const std::string shown = printable(value, 200);
  EXPECT_EQ(shown, std::string(200, 'x') + "... (10000000 bytes)");
  // 199 ASCII bytes, then a two-byte character: it is shown whole or not at all.
  const std::string text = std::string(199, 'a') + "\xC3\xBC" + "tail";
  const std::string cut = printable(text, 200);
  EXPECT_EQ(cut.substr(0, 201), std::string(199, 'a') + "\xC3\xBC");
  EXPECT_TRUE(is_utf8(cut));
}

TEST(Utf8, RefusesOverlongSurrogateOutOfRangeAndTruncatedSequences) {
  EXPECT_TRUE(is_utf8("plain"));
  EXPECT_TRUE(is_utf8("\xE2\x82\xAC \xF0\x9F\x98\x80"));  // € and an emoji
  EXPECT_FALSE(is_utf8("\xC0\x80"));                      // overlong NUL
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));                  // a surrogate
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));              // beyond U+10FFFF
  EXPECT_FALSE(is_utf8("\xE2\x82"));                      // cut short
  EXPECT_FALSE(is_utf8("\xFF"));
}

TEST(InputErrorMessage, QuotesAHugeOrBinaryValueOnOneShortLineWithTheReasonKept) {
  const InputError e("--config", std::string(1'000'000, '[') + std::string("\n\0\xFF", 3), "not valid JSON");
  const std::string what = e.what();
  EXPECT_LT(what.size(), 300u);
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_NE(what.find("(1000003 bytes): not valid JSON"), std::string::npos) << what;
  EXPECT_EQ(e.value().size(), 1'000'003u);  // the value itself is kept whole
  const InputError nul("f", std::string("a\0b", 3), "why");
  EXPECT_STREQ(nul.what(), "f = a\\0b: why");
}

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string json_error(const std::string& text) {
  try {
    parse_json_text(text, "doc.json", "doc.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BoundedJson, TakesDocumentsUpToTheDepthLimitAndRefusesDeeperOnesWithoutRecursion) {
  EXPECT_EQ(json_error(nested(kMaxJsonDepth)), "");
  EXPECT_EQ(parse_json_text(nested(3), "f", "v"), nlohmann::json::parse("[[[]]]"));
  const std::string deeper = "doc.json = doc.json: not valid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
  EXPECT_EQ(json_error(nested(kMaxJsonDepth + 1)), deeper);
  EXPECT_EQ(json_error("{\"linkage\":{\"starts\":" + nested(100'000) + "}}"), deeper);
  EXPECT_EQ(json_error(std::string(100'000, '[')), deeper);  // never closed
}

TEST(BoundedJson, RefusesAKeyGivenTwiceInOneObjectAndNamesIt) {
  EXPECT_EQ(json_error("{\"linkage\":{\"starts\":10},\"linkage\":{\"refine\":3}}"),
            "doc.json = doc.json: not valid JSON: the key \"linkage\" is given twice in one object");
  EXPECT_NE(json_error("{\"a\":{\"b\":1,\"c\":2,\"b\":3}}").find("\"b\" is given twice"), std::string::npos);
  // The same key in two objects, or in an object inside an array, is no repeat.
  EXPECT_EQ(json_error("{\"a\":{\"x\":1},\"b\":{\"x\":2},\"c\":[{\"x\":1},{\"x\":2}]}"), "");
}

TEST(BoundedJson, ReadsWhatTheUnboundedParserReads) {
  const std::string doc = R"({"a": [1, 2.5e-3, {"b": null, "c": "t\u00fc"}], "d": true, "e": {}})";
  EXPECT_EQ(parse_json_text(doc, "f", "v"), nlohmann::json::parse(doc));
  EXPECT_NE(json_error("{\"a\": 1e999}").find("not valid JSON"), std::string::npos);
  EXPECT_NE(json_error("\"\xFF\"").find("not valid JSON"), std::string::npos);  // JSON text is UTF-8
}

TEST(DecimalNumber, OneRuleForEveryTableCell) {
  double v = 0;
  EXPECT_TRUE(finite_decimal("+1.5", &v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(finite_decimal("-2e-3", &v));
  EXPECT_EQ(v, -2e-3);
  EXPECT_TRUE(finite_decimal("1e-320", &v));  // a subnormal is a number
  EXPECT_GT(v, 0);
  EXPECT_LT(v, 1e-319);
  EXPECT_TRUE(finite_decimal("1e-400", &v));  // rounds to zero
  EXPECT_EQ(v, 0);
  for (const char* bad : {"", "+", "1e400", "-1e400", "0x10", "0x1.cp0", "inf", "nan", "1.5x", " 1", "1,5", "--1"}) {
    EXPECT_FALSE(finite_decimal(bad, &v)) << bad;
  }
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string t = (fs::temp_directory_path() / "synth-hardening-XXXXXX").string();
    ASSERT_NE(::mkdtemp(t.data()), nullptr);
    dir = t;
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  static std::string text(const std::string& p) { return read_text_file(p, "test"); }
  // Files in the folder whose name marks them as a temporary.
  int temporaries() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().find(kTemporaryMark) != std::string::npos;
    return n;
  }
  fs::path dir;
};

using ReadFile = TempDir;

TEST_F(ReadFile, RefusesAFolderAndAFileOverTheLimit) {
  std::ofstream(path("f.txt")) << "0123456789";
  EXPECT_EQ(read_text_file(path("f.txt"), "--gait"), "0123456789");
  EXPECT_EQ(read_text_file(path("f.txt"), "--gait", 10), "0123456789");
  try {
    read_text_file(path("f.txt"), "--gait", 9);
    FAIL() << "read past the limit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--gait");
    EXPECT_NE(std::string(e.what()).find("the most synth reads"), std::string::npos);
  }
  try {
    read_text_file(dir.string(), "--config");
    FAIL() << "read a folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
}

TEST(CsvCell, QuotesTextHoldingACommaAQuoteOrALineEnd) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(format_csv_table({"x", "name, with comma"}, {{1, 2}}), "x,\"name, with comma\"\n1,2\n");
}

TEST(CsvCell, ATableOfJsonRowsKeepsOneCellPerColumnWhateverItsNamesAndTextsHold) {
  // Family setting names and failure reasons hold commas, quotes and line ends.
  const std::vector<std::string> columns{"id", "linkage.starts, refine", "say \"x\"", "two\nlines"};
  const nlohmann::json rows = nlohmann::json::array({{{"id", "P1"}, {"linkage.starts, refine", "a,b"}, {"two\nlines", 2}}});
  EXPECT_EQ(json_rows_to_csv(columns, rows),
            "id,\"linkage.starts, refine\",\"say \"\"x\"\"\",\"two\nlines\"\nP1,\"a,b\",,2\n");
}

TEST(CsvTable, ARepeatedColumnIsNamedWithTheColumnItRepeats) {
  std::string header;
  for (int k = 0; k < 100'000; ++k) header += "c" + std::to_string(k) + ",";
  header += "c7";
  try {
    parse_csv_table(header + "\n", "rec.csv");
    FAIL() << "a repeated column was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rec.csv:1 column 100001");
    EXPECT_NE(std::string(e.what()).find("repeats column 8"), std::string::npos) << e.what();
  }
}

using OutputFiles = TempDir;

TEST_F(OutputFiles, APreparedTemporaryOrLinkIsNeverFollowed) {
  std::ofstream(path("victim.txt")) << "victim";
  fs::create_symlink(path("victim.txt"), path("x.csv.tmp"));
  write_outputs({{"-o", path("x.csv"), "data\n"}}, {});
  EXPECT_EQ(text(path("victim.txt")), "victim");
  EXPECT_TRUE(fs::is_symlink(path("x.csv.tmp")));
  EXPECT_FALSE(fs::is_symlink(path("x.csv")));
  EXPECT_EQ(text(path("x.csv")), "data\n");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, ANewFileGetsTheUsualPermissions) {
  const mode_t mask = ::umask(022);
  write_outputs({{"-o", path("p.json"), "{}"}}, {});
  ::umask(mask);
  EXPECT_EQ(fs::status(path("p.json")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

TEST_F(OutputFiles, ALinkChainIsFollowedToItsEndADanglingOneCreatesItsTargetALoopIsRefused) {
  fs::create_symlink("b.json", path("a.json"));
  fs::create_symlink("c.json", path("b.json"));  // c.json does not exist
  write_outputs({{"-o", path("a.json"), "chain"}}, {});
  EXPECT_TRUE(fs::is_symlink(path("a.json")));
  EXPECT_TRUE(fs::is_symlink(path("b.json")));
  EXPECT_EQ(text(path("c.json")), "chain");
  fs::create_symlink("loop", path("loop"));
  try {
    write_outputs({{"--csv", path("loop"), "x"}}, {});
    FAIL() << "wrote through a loop";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--csv");
    EXPECT_NE(std::string(e.what()).find("loops"), std::string::npos);
  }
  // Two options naming one file through a link are one file.
  EXPECT_THROW(write_outputs({{"-o", path("c.json"), "1"}, {"--csv", path("a.json"), "2"}}, {}), InputError);
  EXPECT_EQ(text(path("c.json")), "chain");
}

TEST_F(OutputFiles, AFullDeviceIsAReportedFailureAndLeavesNothingBehind) {
  if (::mknod(path("full").c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) GTEST_SKIP() << "mknod needs root";
  try {
    write_outputs({{"-o", path("ok.json"), "{}"}, {"--csv", path("full"), std::string(1 << 16, 'x')}}, {});
    FAIL() << "a write to a full device succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--csv");
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("ok.json")));  // all or nothing
  EXPECT_EQ(temporaries(), 0);
  EXPECT_TRUE(fs::is_character_file(path("full")));
}

}  // namespace
}  // namespace synth
