// The terrain database reader: the bundled terrain_db/, exact values, the
// CSV dialect, every bad-input message, and the `terrains` command.

#include "io/csv_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "core/number_format.hpp"
#include "support/temp_dir.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/model/terrain_columns.hpp"

namespace terramob {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// File units -> SI is one multiplication (MODEL.md N1).
constexpr double kConversionTol = 1e-15;  // relative
constexpr double kRadPerDeg = M_PI / 180.0;

const std::string kSourceDir = TERRAMOB_SOURCE_DIR;
const std::string kDbDir = kSourceDir + "/terrain_db";
const std::string kDataDir = kSourceDir + "/tests/data";

using testing::TempDir;

// --- The bundled database ---------------------------------------------------

// --- CSV dialect --------------------------------------------------------------

TEST(CsvLine, SplitsPlainAndQuotedFields) {
  EXPECT_THAT(SplitCsvLine("a,b,,c", "f", 1), ElementsAre("a", "b", "", "c"));
  EXPECT_THAT(SplitCsvLine("a,", "f", 1), ElementsAre("a", ""));
  EXPECT_THAT(SplitCsvLine("", "f", 1), ElementsAre(""));
  EXPECT_THAT(SplitCsvLine(" a , b ", "f", 1), ElementsAre("a", "b"));
  // Every blank TrimBlanks cuts, at either end; a field of blanks is empty.
  EXPECT_THAT(SplitCsvLine("\t a\r,  ,b\n, \t ", "f", 1), ElementsAre("a", "", "b", ""));
  EXPECT_THAT(SplitCsvLine("1.25 x ,a b", "f", 1), ElementsAre("1.25 x", "a b"));
  EXPECT_THAT(SplitCsvLine("x,\"Wong, Table 2.3\",1", "f", 1),
              ElementsAre("x", "Wong, Table 2.3", "1"));
  EXPECT_THAT(SplitCsvLine("\"say \"\"hi\"\"\",\"\"", "f", 1), ElementsAre("say \"hi\"", ""));
}

TEST(CsvLine, ErrorsNameFileLineAndColumn) {
  EXPECT_THAT([] { SplitCsvLine("a,\"open", "x.csv", 7); },
              ThrowsMessage<InputError>(HasSubstr("x.csv:7: column 2: unterminated quoted field")));
  EXPECT_THAT([] { SplitCsvLine("a,b\"c", "x.csv", 7); },
              ThrowsMessage<InputError>(HasSubstr("x.csv:7: column 2: a '\"' inside")));
  // The field as written, blanks and all.
  EXPECT_THAT([] { SplitCsvLine("a, b\"c ,d", "x.csv", 7); },
              ThrowsMessage<InputError>(HasSubstr("unquoted field ' b\"c '")));
  EXPECT_THAT([] { SplitCsvLine("\"a\"b,c", "x.csv", 7); },
              ThrowsMessage<InputError>(HasSubstr("column 1: text after the closing quote")));
}

// The header check every reader shares: field indices, and the three
// messages with file, line and the column named.
TEST(CsvHeader, IndexesKnownColumnsAndNamesEachProblem) {
  const std::vector<std::string> columns = {"parameter", "low", "high", "scale"};
  const auto index =
      IndexHeaderLine("high,parameter,low", columns, {"parameter", "low"},
                      "parameter, low, high, scale", "parameter and low", "r.csv", 1);
  EXPECT_EQ(index.at("high"), 0u);
  EXPECT_EQ(index.at("parameter"), 1u);
  EXPECT_EQ(index.at("low"), 2u);
  EXPECT_EQ(index.count("scale"), 0u);
  auto header = [&](const char* text) {
    return [=] {
      IndexHeaderLine(text, columns, {"parameter", "low"}, "parameter, low, high, scale",
                      "parameter and low", "r.csv", 3);
    };
  };
  EXPECT_THAT(header("parameter,low,hi"),
              ThrowsMessage<InputError>(
                  HasSubstr("r.csv:3: unknown column 'hi': expected parameter, low, high, scale")));
  EXPECT_THAT(header("parameter,low,low"),
              ThrowsMessage<InputError>(HasSubstr("r.csv:3: column 'low' appears twice")));
  EXPECT_THAT(header("parameter,high"),
              ThrowsMessage<InputError>(
                  HasSubstr("r.csv:3: missing column 'low': expected parameter and low")));
}

TEST(CsvLine, QuoteCsvFieldRoundTrips) {
  for (const std::string field : {"plain", "a,b", "say \"hi\"", " padded ", "", "x\"", ","}) {
    const std::vector<std::string> back = SplitCsvLine(QuoteCsvField(field), "f", 1);
    ASSERT_EQ(back.size(), 1u) << field;
    EXPECT_EQ(back[0], field);
  }
  EXPECT_EQ(QuoteCsvField("plain"), "plain");
  EXPECT_EQ(QuoteCsvField("a,b"), "\"a,b\"");
}

TEST(CsvLine, EachOfTheFourSpecialCharactersAnywhereInAFieldQuotesIt) {
  for (const char special : {',', '"', '\r', '\n'}) {
    for (const std::size_t at : {0u, 5u, 10u}) {
      std::string field = "1285.04055021";  // a number of the batch's rows, plain alone
      ASSERT_EQ(QuoteCsvField(field), field);
      field.insert(at, 1, special);
      const std::string quoted = QuoteCsvField(field);
      ASSERT_GE(quoted.size(), field.size() + 2) << int(special) << " at " << at;
      EXPECT_EQ(quoted.front(), '"') << int(special) << " at " << at;
      EXPECT_EQ(quoted.back(), '"') << int(special) << " at " << at;
    }
  }
}

TEST(CsvLine, AppendQuotedCsvFieldAppendsWhatQuoteCsvFieldGives) {
  // Blanks at either end (TrimBlanks would cut them) are quoted; inside they are not.
  const std::vector<std::string> fields = {
      "plain", "a,b", "say \"hi\"", " padded",     "padded\t",          "a b",
      "",      "x\"", ",",          "line\nbreak", std::string(1, '\0')};
  for (const std::string& field : fields) {
    std::string text = "head,";
    AppendQuotedCsvField(field, &text);
    EXPECT_EQ(text, "head," + QuoteCsvField(field)) << field;
  }
  EXPECT_EQ(QuoteCsvField("a b"), "a b");
  EXPECT_EQ(QuoteCsvField("padded\t"), "\"padded\t\"");
  EXPECT_EQ(QuoteCsvField(std::string(1, '\0')), std::string(1, '\0'));
}

// --- Bad input: every message names file, line, field/column and value -------

// --- The `terrains` command ---------------------------------------------------

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

}  // namespace
}  // namespace terramob
