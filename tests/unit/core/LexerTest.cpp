// SPDX-License-Identifier: GPL-3.0-or-later
// DictionaryLexer: token kinds, text, values and line numbers (case-workflow.md 1.2).
#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

using namespace era;
using K = Token::Kind;

namespace {

std::vector<Token> lex(const std::string& text) { return DictionaryLexer::tokenize(text, "test"); }

TEST(Lexer, CommentsAreSkippedAndLinesCounted) {
    const auto t = lex("// line comment\na /* block\ncomment */ b\n\n  c // end");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].text, "a");
    EXPECT_EQ(t[0].line, 2);
    EXPECT_EQ(t[1].text, "b");
    EXPECT_EQ(t[1].line, 3);
    EXPECT_EQ(t[2].text, "c");
    EXPECT_EQ(t[2].line, 5);
}

TEST(Lexer, IntegersAndFloats) {
    const auto t = lex("1 -3 1e-3 .5 2.0 5. -0.5e+02 3000000000");
    ASSERT_EQ(t.size(), 8u);
    EXPECT_EQ(t[0].kind, K::Integer);
    EXPECT_EQ(t[0].integer, 1);
    EXPECT_EQ(t[1].kind, K::Integer);
    EXPECT_EQ(t[1].integer, -3);
    EXPECT_EQ(t[2].kind, K::Float);
    EXPECT_DOUBLE_EQ(t[2].number, 1e-3);
    EXPECT_EQ(t[3].kind, K::Float);
    EXPECT_DOUBLE_EQ(t[3].number, 0.5);
    EXPECT_EQ(t[4].kind, K::Float);
    EXPECT_EQ(t[4].text, "2.0");  // as written
    EXPECT_EQ(t[5].kind, K::Float);
    EXPECT_DOUBLE_EQ(t[6].number, -50.0);
    EXPECT_EQ(t[7].kind, K::Integer);  // our integers are 64-bit
    EXPECT_EQ(t[7].integer, 3000000000LL);
}

TEST(Lexer, LoneMinusAndPlusArePunctuation) {
    const auto t = lex("- 5 +5");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_TRUE(t[0].isPunctuation('-'));
    EXPECT_EQ(t[1].integer, 5);
    EXPECT_TRUE(t[2].isPunctuation('+'));
    EXPECT_EQ(t[3].integer, 5);
}

TEST(Lexer, NumberFollowedByLettersIsNumberThenWord) {
    const auto t = lex("2D");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].integer, 2);
    EXPECT_EQ(t[1].text, "D");
}

TEST(Lexer, Punctuation) {
    const auto t = lex("; ( ) { } : , = + * /");
    const std::string expected = ";(){}:,=+*/";
    ASSERT_EQ(t.size(), expected.size());
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(t[i].isPunctuation(expected[i])) << i;
}

TEST(Lexer, WordsKeepBalancedParentheses) {
    const auto t = lex("div(phi,U) List<vector> grad(div(a,b)) (x)");
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(t[0].text, "div(phi,U)");
    EXPECT_EQ(t[1].text, "List<vector>");
    EXPECT_EQ(t[2].text, "grad(div(a,b))");
    EXPECT_TRUE(t[3].isPunctuation('('));
    EXPECT_EQ(t[4].text, "x");  // an unbalanced ')' ends the word
    EXPECT_TRUE(t[5].isPunctuation(')'));
}

TEST(Lexer, UnbalancedParenthesisInWordIsAnError) {
    try {
        lex("a\nf(x y");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("Missing 1 closing ')' in 'f(x'"), std::string::npos) << e.message();
        EXPECT_EQ(e.where().line, 2);
    }
}

TEST(Lexer, StringsWithEscapesSpanningLines) {
    const auto t = lex("\"say \\\"hi\\\"\" \"a\\\\b \\t\" \"first \\\nsecond\" x");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].kind, K::String);
    EXPECT_EQ(t[0].text, "say \"hi\"");
    EXPECT_EQ(t[1].text, "a\\\\b \\t");  // other escapes are kept as written (OpenFOAM)
    EXPECT_EQ(t[2].text, "first \nsecond");
    EXPECT_EQ(t[2].line, 1);
    EXPECT_EQ(t[3].line, 2);
    // written back quoted, with the escapes restored
    EXPECT_EQ(t[0].toString(), "\"say \\\"hi\\\"\"");
    EXPECT_EQ(t[2].toString(), "\"first \\\nsecond\"");
}

TEST(Lexer, RawNewlineInStringIsAnError) {
    try {
        lex("\n\"line1\nline2\"");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message().rfind("found '\\n' while reading string \"line1...\"", 0), 0u) << e.message();
        EXPECT_EQ(e.where().line, 2);
    }
}

TEST(Lexer, Variables) {
    const auto t = lex("$name ${a/b} $a/b $../x $:x ($v)");
    ASSERT_EQ(t.size(), 8u);
    EXPECT_EQ(t[0].kind, K::Variable);
    EXPECT_EQ(t[0].text, "name");
    EXPECT_EQ(t[1].text, "a/b");
    EXPECT_EQ(t[2].text, "a/b");
    EXPECT_EQ(t[3].text, "../x");
    EXPECT_EQ(t[4].text, ":x");
    EXPECT_TRUE(t[5].isPunctuation('('));
    EXPECT_EQ(t[6].text, "v");
    EXPECT_TRUE(t[7].isPunctuation(')'));
}

TEST(Lexer, DirectivesAndVerbatim) {
    const auto t = lex("#include \"f\" #{ int x;\n return x; #} #remove");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].kind, K::Directive);
    EXPECT_EQ(t[0].text, "include");
    EXPECT_EQ(t[1].kind, K::String);
    EXPECT_EQ(t[2].kind, K::Verbatim);
    EXPECT_EQ(t[2].text, " int x;\n return x; ");
    EXPECT_EQ(t[3].text, "remove");
    EXPECT_EQ(t[3].line, 2);
}

TEST(Lexer, DimensionsAreOneToken) {
    const auto t = lex("[1 -3 0 0 0 0 0] [ m/s ] [\n-]");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, K::Dimensions);
    EXPECT_EQ(t[0].text, "1 -3 0 0 0 0 0");
    EXPECT_EQ(t[1].text, "m/s");
    EXPECT_EQ(t[2].text, "-");
}

TEST(Lexer, LongInputIsLinear) {
    // 200000 numbers on 20000 lines: every token and line is seen once
    std::string text;
    for (int i = 0; i < 20000; ++i) text += "1.5 2 3 4 5 6 7 8 9 10\n";
    DictionaryLexer lexer(text, "big");
    Token t;
    long count = 0;
    double sum = 0;
    int lastLine = 0;
    while (lexer.next(t)) {
        ++count;
        sum += t.number;
        lastLine = t.line;
    }
    EXPECT_EQ(count, 200000);
    EXPECT_DOUBLE_EQ(sum, 20000 * 55.5);
    EXPECT_EQ(lastLine, 20000);
}

}  // namespace
