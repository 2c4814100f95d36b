// Parser layer alone: text to blocks (no machine state).
#include "io/gcode_parser.h"

#include <gtest/gtest.h>

namespace tpfit {
namespace {

Program Parse(const std::string& text) {
  Program program;
  const Status status = ParseBlocks(text, "t.ngc", &program);
  EXPECT_TRUE(status.ok()) << status.message();
  return program;
}

std::string ParseError(const std::string& text) {
  Program program;
  const Status status = ParseBlocks(text, "t.ngc", &program);
  EXPECT_FALSE(status.ok()) << "accepted: " << text;
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  return status.message();
}

TEST(GcodeParser, SplitsWordsWrittenWithoutSpaces) {
  const Program p = Parse("G1X1.5Y-2\n");
  ASSERT_EQ(p.blocks.size(), 1u);
  const Block& b = p.blocks[0];
  const WordRange words = p.WordsOf(b);
  ASSERT_EQ(words.size(), 3u);
  EXPECT_EQ(words[0].letter, 'G');
  EXPECT_EQ(words[0].value, 1.0);
  EXPECT_EQ(words[1].letter, 'X');
  EXPECT_EQ(words[1].value, 1.5);
  EXPECT_EQ(words[1].column, 3u);
  EXPECT_EQ(words[2].letter, 'Y');
  EXPECT_EQ(words[2].value, -2.0);
  EXPECT_EQ(words[2].column, 7u);
  EXPECT_EQ(b.NumberText(words[2]), "-2");
}

TEST(GcodeParser, AcceptsLowerCaseAndSpacesBetweenLetterAndNumber) {
  const Program p = Parse("g01 x 1.25 y+.5\n");
  const Block& b = p.blocks[0];
  const WordRange words = p.WordsOf(b);
  ASSERT_EQ(words.size(), 3u);
  EXPECT_EQ(words[1].letter, 'X');
  EXPECT_EQ(words[1].value, 1.25);
  EXPECT_EQ(words[2].value, 0.5);
  EXPECT_EQ(b.NumberText(words[0]), "01");
  EXPECT_EQ(b.NumberText(words[2]), "+.5");
}

TEST(GcodeParser, KeepsEachNumbersPrintedText) {
  const Program p = Parse("X1.50000 Y-0.0 Z10.\n");
  const Block& b = p.blocks[0];
  const WordRange words = p.WordsOf(b);
  EXPECT_EQ(b.NumberText(words[0]), "1.50000");
  EXPECT_EQ(b.NumberText(words[1]), "-0.0");
  EXPECT_EQ(b.NumberText(words[2]), "10.");
  EXPECT_EQ(words[2].value, 10.0);
}

TEST(GcodeParser, KeepsRawTextAndBothCommentKinds) {
  const std::string line = "N20 G0 X0  (rapid to start) Y1 ; tail note";
  const Program p = Parse(line + "\n");
  const Block& b = p.blocks[0];
  const WordRange words = p.WordsOf(b);
  EXPECT_EQ(b.raw, line);
  ASSERT_EQ(b.comments.size(), 2u);
  EXPECT_EQ(b.comments[0], "rapid to start");
  EXPECT_EQ(b.comments[1], " tail note");
  ASSERT_EQ(words.size(), 4u);
  EXPECT_EQ(words[0].letter, 'N');
  EXPECT_EQ(words[0].value, 20.0);
  EXPECT_EQ(words[3].letter, 'Y');
}

TEST(GcodeParser, RecognisesPercentControllerAndBlockDeleteLines) {
  const Program p = Parse("%\n$H\n/G1 X1\nO100 sub\n  % \n");
  ASSERT_EQ(p.blocks.size(), 5u);
  EXPECT_EQ(p.blocks[0].kind, Block::Kind::kPercent);
  EXPECT_EQ(p.blocks[1].kind, Block::Kind::kController);
  EXPECT_TRUE(p.WordsOf(p.blocks[1]).empty());
  EXPECT_TRUE(p.blocks[2].block_delete);
  EXPECT_EQ(p.WordsOf(p.blocks[2]).size(), 2u);
  EXPECT_EQ(p.WordsOf(p.blocks[3])[0].letter, 'O');
  EXPECT_EQ(p.blocks[3].o_keyword, "sub");
  EXPECT_EQ(p.blocks[4].kind, Block::Kind::kPercent);
  EXPECT_TRUE(p.has_program_end);
}

// rs274 stops reading at M2/M30 or at the closing '%': what follows is kept
// verbatim but not parsed, so text there is no error.
TEST(GcodeParser, TextAfterTheProgramEndIsKeptButNotRead) {
  for (const char* text : {"G1 X1\nM2\nthis is # not G-code [\nX2\n",
                           "%\nG1 X1\n%\nnotes ### here\n", "G1 X1\nm30 (end)\n&&\n"}) {
    SCOPED_TRACE(text);
    const Program p = Parse(text);
    EXPECT_TRUE(p.has_program_end);
    EXPECT_EQ(p.blocks.back().kind, Block::Kind::kAfterEnd);
    EXPECT_TRUE(p.WordsOf(p.blocks.back()).empty());
  }
  // A leading '%' opens the program; it is no end by itself, nor is a
  // block-deleted M2.
  EXPECT_FALSE(Parse("%\nG1 X1\n").has_program_end);
  EXPECT_FALSE(Parse("G1 X1\n/M2\nG1 X2\n").has_program_end);
  EXPECT_FALSE(Parse("G1 X1\nM3 S100\n").has_program_end);
}

// rs274 reads "X1 0" as X10 and "X 1 . 5" as X1.5.
TEST(GcodeParser, SpacesInsideNumbersAreIgnoredAsRs274Does) {
  const Program p = Parse("G1 X1 0 Y 1 . 5 Z- 2\tF 1 00\nO100 sub\n");
  const WordRange w = p.WordsOf(p.blocks[0]);
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w[1].value, 10.0);
  EXPECT_EQ(w[2].value, 1.5);
  EXPECT_EQ(w[3].value, -2.0);
  EXPECT_EQ(w[4].value, 100.0);
  EXPECT_EQ(p.blocks[0].NumberText(w[1]), "1 0");
  EXPECT_EQ(p.blocks[1].o_keyword, "sub");
}

TEST(GcodeParser, CrOnlyLineEndingsAreRefusedWithTheReason) {
  Program p;
  const Status s = ParseBlocks("G21 G90\rG0 X0 Y0\rG1 X1 F100\rM2\r", "mac.nc", &p);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(s.message().rfind("mac.nc:1:8: line endings are CR only", 0), 0u) << s.message();
}

TEST(GcodeParser, TinyNumbersAreCalledUnderflowsNotOverflows) {
  Program p;
  const std::string tiny = "G1 X0." + std::string(400, '0') + "1\n";
  Status s = ParseBlocks(tiny, "t.nc", &p);
  EXPECT_NE(s.message().find("underflows"), std::string::npos) << s.message();
  s = ParseBlocks("G1 X1e-400\n", "t.nc", &p);
  EXPECT_NE(s.message().find("underflows"), std::string::npos) << s.message();
  s = ParseBlocks("G1 X1" + std::string(400, '0') + "\n", "t.nc", &p);
  EXPECT_NE(s.message().find("overflows"), std::string::npos) << s.message();
}

TEST(GcodeParser, RemembersLineEndingsAndMissingFinalNewline) {
  const Program p = Parse("G0 X1\r\nG1 X2\r\n\r\nG1 X3");
  ASSERT_EQ(p.blocks.size(), 4u);
  EXPECT_EQ(p.blocks[0].ending, LineEnding::kCrLf);
  EXPECT_EQ(p.blocks[0].raw, "G0 X1");
  EXPECT_EQ(p.blocks[2].raw, "");
  EXPECT_EQ(p.blocks[3].ending, LineEnding::kNone);
  EXPECT_EQ(p.blocks[3].line, 4);
  EXPECT_EQ(p.dominant_line_ending, LineEnding::kCrLf);
}

TEST(GcodeParser, EmptyTextHasNoBlocks) {
  EXPECT_TRUE(Parse("").blocks.empty());
  EXPECT_EQ(Parse("\n").blocks.size(), 1u);
}

TEST(GcodeParser, RejectsUnknownLetterAtItsColumn) {
  EXPECT_EQ(ParseError("G1 X1\nG1 X2 E5\n"), "t.ngc:2:7: unknown word letter 'E'");
}

TEST(GcodeParser, RejectsMalformedNumber) {
  EXPECT_EQ(ParseError("G1 X1.2.3\n"), "t.ngc:1:4: malformed number '1.2.3' after 'X'");
  EXPECT_EQ(ParseError("G1 X1e3\n"), "t.ngc:1:4: malformed number '1e3' after 'X'");
}

TEST(GcodeParser, RejectsLetterWithoutNumber) {
  EXPECT_EQ(ParseError("G1 X Y2\n"), "t.ngc:1:4: missing number after 'X'");
  EXPECT_EQ(ParseError("G1 Y-\n"), "t.ngc:1:4: missing number after 'Y'");
}

TEST(GcodeParser, RejectsNanAndInfinity) {
  EXPECT_EQ(ParseError("G1 Xnan\n"), "t.ngc:1:4: number after 'X' is not finite: 'nan'");
  EXPECT_EQ(ParseError("G1 Y-inf\n"), "t.ngc:1:4: number after 'Y' is not finite: '-inf'");
}

TEST(GcodeParser, RejectsNumbersThatOverflowToInfinity) {
  EXPECT_EQ(ParseError("G1 Z1e400\n"),
            "t.ngc:1:4: number '1e400' after 'Z' overflows (out of range for a double)");
  const std::string huge(400, '9');
  EXPECT_EQ(ParseError("G1 Z" + huge + "\n"),
            "t.ngc:1:4: number '" + huge + "' after 'Z' overflows (out of range for a double)");
}

TEST(GcodeParser, RejectsUnclosedCommentAndParameters) {
  EXPECT_EQ(ParseError("G0 X1 (open\n"), "t.ngc:1:7: unclosed comment '('");
  EXPECT_EQ(ParseError("#1=2\n"),
            "t.ngc:1:1: unsupported '#': parameters and expressions are not supported");
  EXPECT_EQ(ParseError("G1 X[1+2]\n"), "t.ngc:1:4: missing number after 'X'");
}

}  // namespace
}  // namespace tpfit
