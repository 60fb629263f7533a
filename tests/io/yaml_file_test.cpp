// uno's YAML reader (io/yaml_file): each construct of the subset it reads,
// the errors with their lines, and the malformed shapes on which OpenCV
// 4.6's parser never returned (now ordinary errors, in linear time).
#include "io/yaml_file.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace uno::io {
namespace {

constexpr const char* kPath = "f.yaml";

// Parses text; the test fails if it does not parse.
void parse_ok(YamlFile* file, const std::string& text) {
  const Status s = file->parse(kPath, text);
  ASSERT_TRUE(s.ok()) << s.error().message << "\n--- in:\n" << text;
}

// The error must start with "f.yaml:LINE: " and say `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  YamlFile file;
  const Status s = file.parse(kPath, text);
  ASSERT_FALSE(s.ok()) << "expected an error from:\n" << text;
  EXPECT_EQ(s.error().code, ErrorCode::kInput);
  const std::string prefix = std::string(kPath) + ":" + std::to_string(line) + ": ";
  EXPECT_EQ(s.error().message.rfind(prefix, 0), 0u) << s.error().message << " (wanted line " << line << ")";
  EXPECT_NE(s.error().message.find(what), std::string::npos) << s.error().message << " (wanted '" << what << "')";
}

// A text the reader must refuse, the line its error names, and what it says.
struct BadYaml {
  const char* text;
  int line;
  const char* what;
};

TEST(YamlFile, ScalarsAndTheirTypes) {
  YamlFile file;
  parse_ok(&file,
           "i: 640\nneg: -3\nplus: +7\nr: 5.2e+02\ndot: 0.\nlead: .5\ninf: -.inf\nnan: .nan\n"
           "big: 99999999999999999999\ntext: pinhole\nyes: true\ntime: 12:00:00\nsq: 'it''s'\n"
           "dq: \"a\\tb # not a comment\"\nnum_text: \"640\"\nhash: a#b\nempty:\n");
  const YamlNode root = file.root();
  ASSERT_TRUE(root.is_map());
  EXPECT_EQ(root.size(), 17u);
  EXPECT_TRUE(root["i"].is_integer());
  EXPECT_EQ(root["i"].integer(), 640);
  EXPECT_EQ(root["neg"].integer(), -3);
  EXPECT_EQ(root["plus"].integer(), 7);
  EXPECT_FALSE(root["r"].is_integer());
  EXPECT_EQ(root["r"].number(), 520.0);
  EXPECT_EQ(root["dot"].number(), 0.0);
  EXPECT_EQ(root["lead"].number(), 0.5);
  EXPECT_TRUE(std::isinf(root["inf"].number()) && root["inf"].number() < 0);
  EXPECT_TRUE(std::isnan(root["nan"].number()));
  EXPECT_TRUE(root["big"].is_number());  // beyond 64 bits: a real, not wrapped
  EXPECT_FALSE(root["big"].is_integer());
  EXPECT_EQ(root["text"].text(), "pinhole");
  EXPECT_TRUE(root["yes"].is_string());
  EXPECT_EQ(root["time"].text(), "12:00:00");
  EXPECT_EQ(root["sq"].text(), "it's");
  EXPECT_EQ(root["dq"].text(), "a\tb # not a comment");
  EXPECT_TRUE(root["num_text"].is_string());
  EXPECT_EQ(root["hash"].text(), "a#b");
  EXPECT_TRUE(root["empty"].exists());
  EXPECT_TRUE(root["empty"].is_empty());
  EXPECT_FALSE(root["absent"].exists());
  EXPECT_EQ(root["text"].line(), 10);
}

TEST(YamlFile, CommentsEverywhere) {
  YamlFile file;
  parse_ok(&file, "# head\n  # indented\nkey: 3 # after\nflow: [1, # one\n  2] # two\nq: \"x\" # after a string\n");
  EXPECT_EQ(file.root()["key"].integer(), 3);
  EXPECT_EQ(file.root()["flow"].size(), 2u);
  EXPECT_EQ(file.root()["q"].text(), "x");
}

TEST(YamlFile, OpenCvHeaderAndMatrix) {
  YamlFile file;
  parse_ok(&file, "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: d\n   data: [ 1., 2, 3e0 ]\n");
  const YamlNode k = file.root()["K"];
  ASSERT_TRUE(k.is_map());
  EXPECT_EQ(k.tag(), "!!opencv-matrix");
  EXPECT_EQ(k.line(), 3);
  EXPECT_EQ(k["rows"].integer(), 1);
  EXPECT_EQ(k["dt"].text(), "d");
  ASSERT_EQ(k["data"].size(), 3u);
  EXPECT_EQ(k["data"][2].number(), 3.0);
  YamlFile standard;
  parse_ok(&standard, "%YAML 1.2\n---\na: 1\n...\n# trailing comment\n");
  EXPECT_EQ(standard.root()["a"].integer(), 1);
  // As Windows editors save it (a byte-order mark, CRLF), with OpenCV's
  // spelling of NaN and infinity.
  YamlFile windows;
  parse_ok(&windows, "\xEF\xBB\xBF%YAML:1.0\r\n---\r\nn: .Nan\r\ni: -.Inf\r\nk: [1,\r\n 2]\r\n");
  EXPECT_TRUE(std::isnan(windows.root()["n"].number()));
  EXPECT_TRUE(std::isinf(windows.root()["i"].number()));
  EXPECT_EQ(windows.root()["k"][1].integer(), 2);
  EXPECT_EQ(windows.root()["k"].line(), 5);
}

TEST(YamlFile, BlockSequencesIndentedAndLevelWithTheirKey) {
  YamlFile file;
  parse_ok(&file,
           "cam0:\n  T:\n  - [1, 2]\n  - [3, 4]\n  after: x\n  deeper:\n    - 5\n    -   6\n    -\n      - 7\n"
           "  compact:\n  - a: 1\n    b: 2\n  - - 8\n    - 9\n");
  const YamlNode cam = file.root()["cam0"];
  ASSERT_TRUE(cam["T"].is_sequence());
  ASSERT_EQ(cam["T"].size(), 2u);
  EXPECT_EQ(cam["T"][1][0].integer(), 3);
  EXPECT_EQ(cam["T"][1].line(), 4);
  EXPECT_EQ(cam["after"].text(), "x");
  ASSERT_EQ(cam["deeper"].size(), 3u);
  EXPECT_EQ(cam["deeper"][1].integer(), 6);
  EXPECT_EQ(cam["deeper"][2][0].integer(), 7);
  const YamlNode compact = cam["compact"];
  ASSERT_EQ(compact.size(), 2u);
  EXPECT_EQ(compact[0]["b"].integer(), 2);
  EXPECT_EQ(compact[1][1].integer(), 9);
}

TEST(YamlFile, FlowCollectionsOverLines) {
  YamlFile file;
  parse_ok(&file,
           "data: [0.1, -0.2,\n         3,\n        -4.5e-1, ]\nm: {rows: 2, 'cols': 1, data: [[1], [2]], none: }\n"
           "empty: []\nlater:\n  [7, 8]\n");
  const YamlNode data = file.root()["data"];
  ASSERT_EQ(data.size(), 4u);
  EXPECT_EQ(data[3].number(), -0.45);
  const YamlNode m = file.root()["m"];
  EXPECT_EQ(m["cols"].integer(), 1);
  EXPECT_EQ(m["data"][1][0].integer(), 2);
  EXPECT_TRUE(m["none"].is_empty());
  EXPECT_TRUE(file.root()["empty"].is_sequence());
  EXPECT_EQ(file.root()["empty"].size(), 0u);
  EXPECT_EQ(file.root()["later"][1].integer(), 8);
}

TEST(YamlFile, EmptyDocumentsHaveNoKeys) {
  for (const char* text : {"", "\n\n", "# only a comment\n", "%YAML:1.0\n---\n", "---\n...\n"}) {
    YamlFile file;
    parse_ok(&file, text);
    EXPECT_EQ(file.root().size(), 0u) << text;
    EXPECT_FALSE(file.root()["a"].exists());
  }
}

TEST(YamlFile, ErrorsNameTheirLine) {
  const BadYaml cases[] = {
      {"a: 1\nb: [1, 2\nc: 3\n", 3, "expected ',' or ']'"},
      {"a: 1\nb: [1, 2\n", 2, "'[' is never closed"},
      {"a: [1, 2}\n", 1, "'}' closes a '['"},
      {"a: [1,, 2]\n", 1, "expected a value"},
      {"a: [1] x\n", 1, "text after the closing bracket"},
      {"a:\n  b: 1\n\tc: 2\n", 3, "tab in the indentation"},
      {"a:\n    b: 1\n  c: 2\n", 3, "indentation matches no enclosing block"},
      {"a: 1\n  b: 2\n", 2, "indentation matches no enclosing block"},
      {"a:\n  - 1\n  b: 2\n", 3, "expected a '- ' item"},
      {"a:\n  b: 1\n  - 2\n", 3, "a '- ' item where a key was expected"},
      {"a: \"open\n", 1, "does not end on its line"},
      {"a: \"\\q\"\n", 1, "escape"},
      {"a: 'x' y\n", 1, "text after the quoted string"},
      {"a: 1\nb: 2\na: 3\n", 3, "key 'a' given twice (first on line 1)"},
      {"m:\n  x: 1\n  x: 2\n", 3, "key 'x' given twice"},
      {"a: &anchor 1\n", 1, "unsupported YAML"},
      {"a: *alias\n", 1, "unsupported YAML"},
      {"a: |\n  text\n", 1, "unsupported YAML"},
      {"- 1\n- 2\n", 1, "unsupported YAML: uno reads a map"},
      {"just text\n", 1, "unsupported YAML"},
      {"a: 1\n---\nb: 2\n", 2, "unsupported YAML: a second document"},
      {"a: 1\n...\nb: 2\n", 3, "unsupported YAML: content after the end"},
      {"%TAG ! x\na: 1\n", 1, "unsupported YAML: a '%' directive"},
      {"a: 1\n%YAML 1.2\n", 2, "unsupported YAML: a '%' directive"},
  };
  for (const BadYaml& c : cases) {
    SCOPED_TRACE(c.text);
    expect_error(c.text, c.line, c.what);
  }
}

// The shapes OpenCV 4.6's parser looped on (tests/fuzz/corpus/*_fixed*
// and the runs since): trailing '-' runs after a scalar, a '-' that starts
// no item, document markers and directives in odd places.
TEST(YamlFile, ShapesThatHungOpenCvAreErrors) {
  expect_error("a: 1,--\n--\n", 2, "expected 'key: value'");
  expect_error("a: 1\n1,--\n", 2, "expected 'key: value'");
  expect_error("$-\n", 1, "unsupported YAML");
  expect_error("a:\n  $-\n  -\n", 3, "indentation matches no enclosing block");
  expect_error(" -x\n-\n-\n", 1, "unsupported YAML");
  expect_error(
      "-------\xd9\xd2-----\n-----\nfa\xad"
      "3e:",
      1, "unsupported YAML");
  expect_error("%YAMcam0:\n  T_cam_L: 1.0\n---\nrate_hz: 20\n", 1, "unsupported YAML");
  expect_error("a: [1, -\n", 1, "'[' is never closed");
  YamlFile file;
  parse_ok(&file, "a: 1,--\n");  // a plain scalar, as YAML reads it
  EXPECT_EQ(file.root()["a"].text(), "1,--");
}

// fuzz_odometry_config (its 10-minute run): an item holding only a tab
// after a compact item ("- - \t") read past the end of the line (UBSan:
// pointer overflow). Kept as tests/fuzz/corpus/*/yaml_tab_item_fixed.yaml.
TEST(YamlFile, ItemsHoldingOnlyBlanksAreEmpty) {
  YamlFile file;
  parse_ok(&file, "k:\n- - \t\n- \t\n-\t\n- \t# c\n");
  const YamlNode k = file.root()["k"];
  ASSERT_EQ(k.size(), 4u);
  EXPECT_TRUE(k[0].is_sequence());
  EXPECT_TRUE(k[0][0].is_empty());
  EXPECT_TRUE(k[1].is_empty());
  EXPECT_TRUE(k[2].is_empty());
  EXPECT_TRUE(k[3].is_empty());
  static constexpr char kFound[] =
      "\n-l0,:\n- #ee:,\xbfh:-ltarhedx0,\0\0#als. # t re t re - #\n- - \t# #0,:\n- #ee:\n- - #:,0,\0\0\0\0c\0 -t:\n"
      "- - #\n- - \t";
  YamlFile fuzzed;
  parse_ok(&fuzzed, std::string(kFound, sizeof kFound - 1));  // the NULs are all inside comments
  EXPECT_EQ(fuzzed.root()["-l0,"].size(), 6u);
}

// Nesting is bounded, block and flow alike, and time is linear: a megabyte
// of brackets, dashes or keys parses (or fails) in well under a second.
TEST(YamlFile, DeepAndLargeInputsAreBounded) {
  expect_error(std::string("a: ").append(100, '['), 1, "nesting deeper than");
  std::string deep;
  for (std::size_t i = 0; i < 40; ++i) {
    deep.append(i, ' ');
    deep.append("k:\n");
  }
  expect_error(deep, 33, "nesting deeper than");
  constexpr std::size_t kLarge = std::size_t{1} << 20;
  const auto start = std::chrono::steady_clock::now();
  expect_error(std::string("a: ").append(kLarge, '['), 1, "nesting deeper than");
  expect_error(std::string("a: 1\n").append(kLarge, '-'), 2, "expected 'key: value'");
  std::string keys;
  for (int i = 0; keys.size() < kLarge; ++i) {
    keys.append("k").append(std::to_string(i)).append(": 1\n");
  }
  YamlFile many;
  parse_ok(&many, keys);
  EXPECT_GT(many.root().size(), 50000u);
  expect_error(keys + "k7: 0\n", static_cast<int>(many.root().size()) + 1, "key 'k7' given twice");
  std::string flow = "a: [";
  for (std::size_t i = 0; flow.size() < kLarge; ++i) flow += "1, -";
  expect_error(flow, 1, "'[' is never closed");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);
}

}  // namespace
}  // namespace uno::io
