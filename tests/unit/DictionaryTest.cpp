// Unit tests of the dictionary module: every construct of the OpenFOAM-style format (issue 2, "Dictionary
// files") and every error, with the file, line, keyword path and found/expected text that the messages carry.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"

using namespace ofreq;
using namespace ofreq::dict;
using testsupport::TempDir;
using testsupport::thrown;
using testsupport::writeFile;

namespace {

// Every in-memory dictionary is shown as the file constant/test, with top-level scope name "test".
Dictionary parse(const std::string& text) {
    return parseString(text, "constant/test", "test");
}

InputError parseError(const std::string& text) {
    return thrown<InputError>([&] { parse(text); });
}

double number(const Dictionary& d, const std::string& keyword) {
    return readNumber(d.lookup(keyword));
}

std::string text(const Entry& e) {
    ValueReader r(e);
    std::string s = r.text();
    r.finish();
    return s;
}

}  // namespace

// ------------------------------------------------------------------------------------------------ constructs

TEST(DictionaryFile, ReadsEveryConstructFromTheDataFolder) {
    const Dictionary d = parseFile(OFREQ_TEST_DATA, "dictionary/kitchenSink", "kitchenSink");

    // FoamFile header.
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(text(d.header()->lookup("location")), "constant");
    EXPECT_EQ(readWord(d.header()->lookup("object")), "kitchenSink");
    EXPECT_NO_THROW(d.checkClass("dictionary"));

    // #include "include/common", which itself includes "sub/more" relative to include/.
    EXPECT_EQ(number(d, "gravity"), 9.81);
    EXPECT_EQ(d.lookup("gravity").file()->displayName, "dictionary/include/sub/more");
    EXPECT_EQ(d.lookup("gravity").firstLine(), 1);
    ASSERT_TRUE(d.lookup("defaults").isDict());
    EXPECT_EQ(d.lookup("defaults").file()->displayName, "dictionary/include/common");

    EXPECT_EQ(number(d, "rho"), 1025);
    EXPECT_EQ(d.lookup("rho").firstLine(), 17);  // counted through the /* */ banner and the header
    EXPECT_EQ(text(d.lookup("title")), "a quoted string; with { } ( ) inside");
    EXPECT_EQ(number(d, "heading"), 1025);  // $rho

    const MatrixX m = readMatrix(d.lookup("matrix"), 3, 2);
    EXPECT_EQ(m(0, 0), 1);
    EXPECT_EQ(m(0, 1), 2);
    EXPECT_EQ(m(2, 0), 5);
    EXPECT_EQ(m(2, 1), 6);

    EXPECT_EQ(readComplex(d.lookup("wave")), Complex(0.5, -1.25e-3));

    // Sub-dictionary with a $defaults merge, an override and a macro from an enclosing scope.
    const Dictionary& f = d.subDict("float");
    EXPECT_EQ(f.path(), "kitchenSink/float");
    EXPECT_EQ(number(f, "mass"), 727010);
    EXPECT_EQ(readWordList(f.lookup("dofs")), (std::vector<std::string>{"heave", "pitch"}));
    EXPECT_EQ(f.lookup("dofs").path(), "kitchenSink/float/dofs");
    EXPECT_EQ(number(f.subDict("drag"), "coefficient"), 9.81);
    EXPECT_EQ(f.subDict("drag").lookup("coefficient").path(), "kitchenSink/float/drag/coefficient");
    EXPECT_EQ(readNumberList(f.lookup("inertia")), (std::vector<double>{2.09e7, 0, 0, 2.13e7, 0, 3.71e7}));
}

TEST(DictionaryHeader, IsOptionalAndItsClassIsChecked) {
    const Dictionary with = parse(
        "FoamFile\n"
        "{\n"
        "    version 2.0;\n"
        "    format ascii;\n"
        "    class dictionary;\n"
        "}\n"
        "a 1;\n");
    ASSERT_NE(with.header(), nullptr);
    EXPECT_EQ(number(*with.header(), "version"), 2.0);
    EXPECT_NO_THROW(with.checkClass("dictionary"));
    EXPECT_NO_THROW(with.allowOnly({"a"}));  // FoamFile is always allowed

    const InputError e = thrown<InputError>([&] { with.checkClass("hydroData"); });
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().firstLine, 5);
    EXPECT_EQ(e.where().path, "test/FoamFile/class");
    EXPECT_CONTAINS(e.what(), "found class dictionary, expected class hydroData");

    const Dictionary without = parse("a 1;\n");
    EXPECT_EQ(without.header(), nullptr);
    EXPECT_NO_THROW(without.checkClass("hydroData"));
}

TEST(DictionaryComments, LineAndBlockCommentsAreDroppedAndLinesStillCounted) {
    const Dictionary d = parse(
        "// a line comment\n"                    // 1
        "mass /* inline */ 5; // trailing\n"     // 2
        "/* a block\n"                           // 3
        "   comment over\n"                      // 4
        "   three lines */\n"                    // 5
        "length 2;  /* holds // and { ( ; */\n"  // 6
        "url \"a//b /* not a comment */\";\n"    // 7
        "width/*glued*/3;\n"                     // 8
        "depth 4;//glued\n");                    // 9
    EXPECT_EQ(number(d, "mass"), 5);
    EXPECT_EQ(number(d, "length"), 2);
    EXPECT_EQ(d.lookup("length").firstLine(), 6);
    EXPECT_EQ(text(d.lookup("url")), "a//b /* not a comment */");
    EXPECT_EQ(number(d, "width"), 3);
    EXPECT_EQ(number(d, "depth"), 4);
    EXPECT_EQ(d.lookup("depth").firstLine(), 9);
    EXPECT_EQ(d.entries().size(), 5u);  // mass, length, url, width, depth
}

TEST(DictionaryValues, NumbersWordsAndStrings) {
    const Dictionary d = parse(
        "int 42;\n"
        "negative -3.5;\n"
        "exponent 2.5e-3;\n"
        "plus +7;\n"
        "leadingDot .25;\n"
        "negativeDot -.5;\n"
        "big 1.7e308;\n"
        "name float;\n"
        "quoted \"two words\";\n"
        "empty \"\";\n");
    EXPECT_EQ(number(d, "int"), 42);
    EXPECT_EQ(number(d, "negative"), -3.5);
    EXPECT_EQ(number(d, "exponent"), 0.0025);
    EXPECT_EQ(number(d, "plus"), 7);
    EXPECT_EQ(number(d, "leadingDot"), 0.25);
    EXPECT_EQ(number(d, "negativeDot"), -0.5);
    EXPECT_EQ(number(d, "big"), 1.7e308);
    EXPECT_EQ(readWord(d.lookup("name")), "float");
    EXPECT_EQ(text(d.lookup("quoted")), "two words");
    EXPECT_EQ(text(d.lookup("empty")), "");
    // A quoted string is not a word where a name is read.
    const InputError e = thrown<InputError>([&] { readWord(d.lookup("quoted")); });
    EXPECT_CONTAINS(e.what(), "found the string \"two words\", expected a word");
}

TEST(DictionarySubDictionaries, CarryScopedPathsAndLines) {
    const Dictionary d = parse(
        "bodies\n"                     // 1
        "{\n"                          // 2
        "    float\n"                  // 3
        "    {\n"                      // 4
        "        mass 5;\n"            // 5
        "        inner { deep 1; }\n"  // 6
        "    }\n"                      // 7
        "}\n");                        // 8
    const Entry& floatEntry = d.subDict("bodies").lookup("float");
    EXPECT_EQ(floatEntry.path(), "test/bodies/float");
    EXPECT_EQ(floatEntry.firstLine(), 3);
    EXPECT_EQ(floatEntry.lastLine(), 7);
    const Dictionary& f = floatEntry.dict();
    EXPECT_EQ(f.path(), "test/bodies/float");
    EXPECT_EQ(f.lookup("mass").path(), "test/bodies/float/mass");
    EXPECT_EQ(f.subDict("inner").lookup("deep").path(), "test/bodies/float/inner/deep");
    EXPECT_EQ(f.subDict("inner").lookup("deep").firstLine(), 6);
    EXPECT_TRUE(f.has("mass"));
    EXPECT_FALSE(f.has("inertia"));
    EXPECT_EQ(f.find("inertia"), nullptr);
}

TEST(DictionaryLists, NestFreely) {
    const Dictionary d = parse(
        "nested (1 (2 (3 4)) ());\n"
        "words (surge heave);\n"
        "none ();\n");
    ValueReader r(d.lookup("nested"));
    r.open("outer");
    EXPECT_EQ(r.countItems(), 3u);  // 1, (2 (3 4)) and ()
    EXPECT_EQ(r.number(), 1);
    r.open("middle");
    EXPECT_EQ(r.countItems(), 2u);
    EXPECT_EQ(r.number(), 2);
    r.open("inner");
    EXPECT_EQ(r.number(), 3);
    EXPECT_EQ(r.number(), 4);
    EXPECT_TRUE(r.closeIfNext());
    EXPECT_TRUE(r.closeIfNext());
    r.open("empty");
    EXPECT_EQ(r.countItems(), 0u);
    EXPECT_TRUE(r.closeIfNext());
    EXPECT_TRUE(r.closeIfNext());
    EXPECT_TRUE(r.atEnd());
    EXPECT_NO_THROW(r.finish());

    EXPECT_EQ(readWordList(d.lookup("words")), (std::vector<std::string>{"surge", "heave"}));
    EXPECT_TRUE(readNumberList(d.lookup("none")).empty());
}

TEST(DictionaryComplex, IsTheListReIm) {
    const Dictionary d = parse(
        "z (1.5 -2);\n"
        "zs ((1 0) (0 1) (-1e3 2.5e-3));\n"
        "short (1);\n"
        "long (1 2 3);\n"
        "bare 1;\n");
    EXPECT_EQ(readComplex(d.lookup("z")), Complex(1.5, -2));
    const std::vector<Complex> zs = readComplexList(d.lookup("zs"));
    ASSERT_EQ(zs.size(), 3u);
    EXPECT_EQ(zs[1], Complex(0, 1));
    EXPECT_EQ(zs[2], Complex(-1e3, 2.5e-3));

    EXPECT_CONTAINS(thrown<InputError>([&] { readComplex(d.lookup("short")); }).what(),
                    "found ')', expected the imaginary part of a complex number (re im)");
    EXPECT_CONTAINS(thrown<InputError>([&] { readComplex(d.lookup("long")); }).what(),
                    "found 3, expected ')' to close the complex number (re im)");
    EXPECT_CONTAINS(thrown<InputError>([&] { readComplex(d.lookup("bare")); }).what(),
                    "found 1, expected '(' to start a complex number (re im)");
}

TEST(DictionaryValues, EscapedQuoteInsideAString) {
    // docs/case-format.md: quoted strings are on one line and \" escapes a quote.
    const Dictionary d = parse("title \"say \\\"hi\\\" twice\";\nnext 1;\n");
    EXPECT_EQ(number(d, "next"), 1);  // the escaped quotes did not end the string
    // BUG (src/dictionary/ValueReader.cpp, ValueReader::text): the string is returned as written, with its
    // backslashes (say \"hi\" twice), although \" is documented as an escaped quote (say "hi" twice).
    EXPECT_EQ(text(d.lookup("title")), "say \"hi\" twice");
}

// ------------------------------------------------------------------------------------------------ #include

TEST(DictionaryInclude, IsRelativeToTheIncludingFile) {
    TempDir dir;
    writeFile(dir / "constant/bodies",
              "FoamFile { version 2.0; format ascii; class dictionary; object bodies; }\n"
              "#include \"shared/common\"\n"
              "float\n"
              "{\n"
              "    #include \"floatMass\"\n"  // constant/floatMass, not constant/shared/floatMass
              "    dofs (heave);\n"
              "}\n");
    writeFile(dir / "constant/shared/common",
              "FoamFile { version 2.0; format ascii; class dictionary; object common; }\n"
              "g 9.81;\n"
              "#include \"deeper/more\"\n");  // constant/shared/deeper/more
    writeFile(dir / "constant/shared/deeper/more", "\n\nrho 1025;\n");
    writeFile(dir / "constant/floatMass", "mass 5;\n");
    writeFile(dir / "constant/shared/floatMass", "mass 999;\n");  // the wrong one: must not be read

    const Dictionary d = parseFile(dir.path(), "constant/bodies", "bodies");
    EXPECT_EQ(number(d, "g"), 9.81);
    EXPECT_EQ(number(d, "rho"), 1025);
    EXPECT_EQ(d.lookup("rho").file()->displayName, "constant/shared/deeper/more");
    EXPECT_EQ(d.lookup("rho").firstLine(), 3);
    EXPECT_EQ(d.lookup("rho").path(), "bodies/rho");
    const Dictionary& f = d.subDict("float");
    EXPECT_EQ(number(f, "mass"), 5);
    EXPECT_EQ(f.lookup("mass").path(), "bodies/float/mass");
    // The included file's FoamFile header is not an entry of the including dictionary.
    int headers = 0;
    for (const Entry& e : d.entries()) headers += e.keyword() == "FoamFile";
    EXPECT_EQ(headers, 1);
}

TEST(DictionaryInclude, ErrorsInsideAnIncludedFileNameThatFile) {
    TempDir dir;
    writeFile(dir / "constant/bodies", "a 1;\n#include \"inc/bad\"\n");
    writeFile(dir / "constant/inc/bad", "ok 1;\nbroken (1 2;\n");
    const InputError e = thrown<InputError>([&] { parseFile(dir.path(), "constant/bodies", "bodies"); });
    EXPECT_EQ(e.where().file, "constant/inc/bad");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_EQ(e.where().path, "bodies/broken");
    EXPECT_CONTAINS(e.what(), "expected ')' to close the '(' opened at line 2");
}

TEST(DictionaryInclude, MissingFileIsAnErrorAtTheDirective) {
    TempDir dir;
    writeFile(dir / "constant/bodies", "a 1;\n\n#include \"nothere\"\n");
    const InputError e = thrown<InputError>([&] { parseFile(dir.path(), "constant/bodies", "bodies"); });
    EXPECT_EQ(e.where().file, "constant/bodies");
    EXPECT_EQ(e.where().firstLine, 3);
    EXPECT_CONTAINS(e.what(), "cannot find the file constant/nothere");

    writeFile(dir / "constant/optional", "a 1;\n#includeIfPresent \"nothere\"\n");
    EXPECT_NO_THROW(parseFile(dir.path(), "constant/optional", "optional"));
}

TEST(DictionaryInclude, NeedsAQuotedNameAndNoCycle) {
    TempDir dir;
    writeFile(dir / "constant/unquoted", "#include common\n");
    EXPECT_CONTAINS(thrown<InputError>([&] { parseFile(dir.path(), "constant/unquoted", "u"); }).what(),
                    "found 'common', expected a quoted file name after #include");
    writeFile(dir / "constant/loop", "a 1;\n#include \"loop\"\n");
    const InputError e = thrown<InputError>([&] { parseFile(dir.path(), "constant/loop", "loop"); });
    EXPECT_CONTAINS(e.what(), "expected no include cycle");
}

TEST(DictionaryFiles, MissingFileOrDirectoryNamesIt) {
    TempDir dir;
    const InputError missing = thrown<InputError>([&] { parseFile(dir.path(), "system/controlDict", "controlDict"); });
    EXPECT_EQ(missing.where().file, "system/controlDict");
    EXPECT_CONTAINS(missing.what(), "cannot find the file system/controlDict");

    std::filesystem::create_directories(dir / "constant/hydroData");
    const InputError directory = thrown<InputError>([&] { parseFile(dir.path(), "constant/hydroData", "h"); });
    EXPECT_CONTAINS(directory.what(), "found a directory, expected the file constant/hydroData");
}

// ------------------------------------------------------------------------------------------------ $macros

TEST(DictionaryMacros, SubstituteValues) {
    const Dictionary d = parse(
        "rho 1025;\n"
        "g 9.81;\n"
        "values (1 $rho 3);\n"
        "rhoCopy $rho;\n"
        "outer { inner { x 4; } }\n"
        "scoped $outer/inner/x;\n"
        "dotted $outer.inner.x;\n"
        "sub { useOuter $g; shadow { g 1; useInner $g; } }\n");
    EXPECT_EQ(readNumberList(d.lookup("values")), (std::vector<double>{1, 1025, 3}));
    EXPECT_EQ(number(d, "rhoCopy"), 1025);
    EXPECT_EQ(number(d, "scoped"), 4);
    EXPECT_EQ(number(d, "dotted"), 4);
    EXPECT_EQ(number(d.subDict("sub"), "useOuter"), 9.81);
    EXPECT_EQ(number(d.subDict("sub").subDict("shadow"), "useInner"), 1);  // the innermost definition wins
}

TEST(DictionaryMacros, SubstituteAndMergeWholeDictionaries) {
    const Dictionary d = parse(
        "base { mass 5; dofs (surge heave); inner { a 1; } }\n"
        "copy $base;\n"
        "merged\n"
        "{\n"
        "    $base;\n"
        "    mass 7;\n"  // overrides the merged mass
        "    extra 1;\n"
        "}\n");
    const Entry& copy = d.lookup("copy");
    ASSERT_TRUE(copy.isDict());
    EXPECT_EQ(copy.dict().path(), "test/copy");
    EXPECT_EQ(number(copy.dict(), "mass"), 5);
    EXPECT_EQ(copy.dict().lookup("mass").path(), "test/copy/mass");
    EXPECT_EQ(copy.dict().subDict("inner").lookup("a").path(), "test/copy/inner/a");

    const Dictionary& m = d.subDict("merged");
    EXPECT_EQ(number(m, "mass"), 7);
    EXPECT_EQ(readWordList(m.lookup("dofs")), (std::vector<std::string>{"surge", "heave"}));
    EXPECT_EQ(m.lookup("dofs").path(), "test/merged/dofs");
    EXPECT_EQ(number(m.subDict("inner"), "a"), 1);
    EXPECT_EQ(number(m, "extra"), 1);
    EXPECT_EQ(m.entries().size(), 4u);  // mass, dofs, inner, extra: the override replaced, not added
    // The original is untouched by the override.
    EXPECT_EQ(number(d.subDict("base"), "mass"), 5);
}

TEST(DictionaryMacros, UndefinedOrMisplacedMacrosAreErrors) {
    const InputError undefined = parseError("a 1;\nb $nope;\n");
    EXPECT_EQ(undefined.where().file, "constant/test");
    EXPECT_EQ(undefined.where().firstLine, 2);
    EXPECT_EQ(undefined.where().path, "test/b");
    EXPECT_CONTAINS(undefined.what(), "found $nope, expected a keyword defined before it");

    // Defined after its use: undefined where it is used.
    EXPECT_CONTAINS(parseError("b $later;\nlater 1;\n").what(), "found $later");

    const InputError merge = parseError("sub { $nothing; }\n");
    EXPECT_EQ(merge.where().path, "test/sub");
    EXPECT_CONTAINS(merge.what(), "found $nothing");

    EXPECT_CONTAINS(parseError("rho 1;\nsub { $rho; }\n").what(),
                    "found $rho where an entry belongs; expected it to name a dictionary");
    EXPECT_CONTAINS(parseError("base { a 1; }\nlist (1 $base);\n").what(), "a dictionary, inside a value");
}

// ------------------------------------------------------------------------------------------------ syntax errors

TEST(DictionaryErrors, MissingSemicolonBetweenValuesIsFoundWhenTheValueIsRead) {
    const Dictionary d = parse(
        "mass 5\n"                    // 1: ';' missing
        "inertia (1 0 0 1 0 1);\n");  // 2
    const InputError e = thrown<InputError>([&] { readNumber(d.lookup("mass")); });
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().path, "test/mass");
    // Line 1 (where the ';' belongs) or line 2 (where 'inertia' was found) may be the reported line; the message
    // must say what was found, that a ';' was expected, and at the end of which line.
    EXPECT_TRUE(e.where().firstLine == 1 || e.where().firstLine == 2) << e.where().firstLine;
    EXPECT_CONTAINS(e.what(), "found 'inertia'");
    EXPECT_CONTAINS(e.what(), "expected ';'");
    EXPECT_CONTAINS(e.what(), "end of line 1");
}

TEST(DictionaryErrors, MissingSemicolonBeforeClosingBrace) {
    const InputError e = parseError(
        "float\n"       // 1
        "{\n"           // 2
        "    mass 5\n"  // 3: ';' missing
        "}\n");         // 4
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().path, "test/float/mass");
    EXPECT_CONTAINS(e.what(), "found '}'");
    EXPECT_CONTAINS(e.what(), "expected ';'");
    EXPECT_CONTAINS(e.what(), "end of line 3");
}

TEST(DictionaryErrors, MissingSemicolonBeforeASubDictionaryPointsAtTheRightLine) {
    // BUG (src/dictionary/Parser.cpp, parseValue, the '{' branch): the hint names the line of the last token
    // collected, out.back().line, which is the keyword of the sub-dictionary (line 2: "float"), not the line
    // where the ';' is missing (line 1, after the value 5). The other branches ('}' and ValueReader::finish)
    // name the right line.
    const InputError e = parseError(
        "mass 5\n"  // 1: ';' missing
        "float\n"   // 2
        "{\n"       // 3
        "}\n");
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().path, "test/mass");
    EXPECT_CONTAINS(e.what(), "found '{'");
    EXPECT_CONTAINS(e.what(), "expected ';'");
    EXPECT_CONTAINS(e.what(), "end of line 1");
}

TEST(DictionaryErrors, MissingSemicolonAtTheEndOfTheFile) {
    const InputError e = parseError("a 1;\nmass 5\n");
    EXPECT_EQ(e.where().path, "test/mass");
    EXPECT_CONTAINS(e.what(), "found the end of the file, expected ';' after the value of mass");
}

TEST(DictionaryErrors, UnclosedBrace) {
    const InputError e = parseError(
        "float\n"          // 1
        "{\n"              // 2
        "    mass 5;\n");  // 3
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().path, "test/float");
    EXPECT_CONTAINS(e.what(), "found the end of the file, expected '}' to close the dictionary opened at line 2");
}

TEST(DictionaryErrors, UnclosedParenthesis) {
    const InputError beforeSemicolon = parseError("a 1;\ninertia (1 0 (0 1);\n");
    EXPECT_EQ(beforeSemicolon.where().firstLine, 2);
    EXPECT_EQ(beforeSemicolon.where().path, "test/inertia");
    EXPECT_CONTAINS(beforeSemicolon.what(), "found ';', expected ')' to close the '(' opened at line 2");

    const InputError atEnd = parseError("a (1 2\n");
    EXPECT_CONTAINS(atEnd.what(), "found the end of the file, expected ')' to close the '(' opened at line 1");

    const InputError beforeBrace = parseError("s\n{\n    a (1 2\n}\n");
    EXPECT_EQ(beforeBrace.where().firstLine, 4);
    EXPECT_CONTAINS(beforeBrace.what(), "found '}', expected ')' to close the '(' opened at line 3");
}

TEST(DictionaryErrors, StrayClosingParenthesisOrBrace) {
    const InputError inValue = parseError("a 1;\nb 1 2);\n");
    EXPECT_EQ(inValue.where().firstLine, 2);
    EXPECT_EQ(inValue.where().path, "test/b");
    EXPECT_CONTAINS(inValue.what(), "found ')' with no '(' to close");

    const InputError asEntry = parseError("a 1;\n)\n");
    EXPECT_EQ(asEntry.where().firstLine, 2);
    EXPECT_CONTAINS(asEntry.what(), "found ')', expected a keyword");

    const InputError brace = parseError("a 1;\n}\n");
    EXPECT_EQ(brace.where().firstLine, 2);
    EXPECT_EQ(brace.where().path, "test");
    EXPECT_CONTAINS(brace.what(), "found '}' with no '{' to close");
}

TEST(DictionaryErrors, UnterminatedStringOrComment) {
    const InputError s = parseError("a 1;\nname \"abc;\nnext 1;\n");
    EXPECT_EQ(s.where().file, "constant/test");
    EXPECT_EQ(s.where().firstLine, 2);
    EXPECT_CONTAINS(s.what(), "found a string that is not closed on its line, expected '\"'");

    const InputError c = parseError("a 1;\n/* never\nclosed\n");
    EXPECT_EQ(c.where().firstLine, 2);
    EXPECT_CONTAINS(c.what(), "found a /* comment that is never closed, expected */");
}

TEST(DictionaryErrors, UnknownDirective) {
    const InputError e = parseError("a 1;\n#inputMode merge;\n");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_EQ(e.where().path, "test");
    EXPECT_CONTAINS(e.what(), "found the directive #inputMode, expected #include or #includeIfPresent");
}

TEST(DictionaryErrors, DuplicateKeyword) {
    const InputError e = parseError("mass 5;\nmass 6;\n");
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_EQ(e.where().path, "test/mass");
    EXPECT_CONTAINS(e.what(), "found the keyword mass a second time (first at constant/test:1)");

    const InputError sub = parseError("b { x 1; }\nc 2;\nb { y 1; }\n");
    EXPECT_EQ(sub.where().firstLine, 3);
    EXPECT_CONTAINS(sub.what(), "found the keyword b a second time (first at constant/test:1)");
}

TEST(DictionaryErrors, BadNumberToken) {
    const InputError e = parseError("a 1;\nb 1.2.3;\n");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_CONTAINS(e.what(), "found '1.2.3', expected a number");
    EXPECT_CONTAINS(parseError("m 5kg;\n").what(), "found '5kg', expected a number");
}

TEST(DictionaryErrors, MessageFormIsFileLinesPathMessage) {
    // core/Errors.hpp: "file:first-last: path: message", parts left out when unknown.
    EXPECT_STREQ(InputError({"constant/bodies", 12, 20, "bodies/float"}, "found x, expected y").what(),
                 "constant/bodies:12-20: bodies/float: found x, expected y");
    EXPECT_STREQ(InputError({"constant/bodies", 3, 3, ""}, "m").what(), "constant/bodies:3: m");
    EXPECT_STREQ(InputError({"", 0, 0, "p"}, "m").what(), "p: m");
    const InputError e({"f", 1, 2, "p"}, "m");
    EXPECT_EQ(e.message(), "m");
}

// ------------------------------------------------------------------------------------------------ value errors

TEST(DictionaryErrors, NonFiniteAndOutOfRangeNumbersAreRejected) {
    const Dictionary d = parse(
        "a nan;\n"
        "b -inf;\n"
        "c Infinity;\n"
        "d 1e400;\n"
        "e -1e400;\n"
        "list (1 nan 3);\n"
        "matrix ((1 2) (3 inf));\n");
    for (const char* k : {"a", "b", "c"}) {
        const InputError e = thrown<InputError>([&] { readNumber(d.lookup(k)); });
        EXPECT_EQ(e.where().path, std::string("test/") + k);
        EXPECT_CONTAINS(e.what(), "expected a number (finite)");
    }
    const InputError big = thrown<InputError>([&] { readNumber(d.lookup("d")); });
    EXPECT_EQ(big.where().firstLine, 4);
    EXPECT_CONTAINS(big.what(), "found 1e400, which is out of the range of a double");
    EXPECT_CONTAINS(thrown<InputError>([&] { readNumber(d.lookup("e")); }).what(), "found -1e400");

    const InputError inList = thrown<InputError>([&] { readNumberList(d.lookup("list")); });
    EXPECT_EQ(inList.where().path, "test/list[1]");
    EXPECT_CONTAINS(inList.what(), "found nan");
    const InputError inMatrix = thrown<InputError>([&] { readMatrix(d.lookup("matrix"), 2, 2); });
    EXPECT_EQ(inMatrix.where().path, "test/matrix[1][1]");
    EXPECT_EQ(inMatrix.where().firstLine, 7);
}

TEST(DictionaryErrors, UnderflowIsOutOfRangeToo) {
    // docs/case-format.md: numbers beyond the range of a double (1e400, 1e-400) are errors.
    const Dictionary d = parse("tiny 1e-400;\n");
    const InputError e = thrown<InputError>([&] { readNumber(d.lookup("tiny")); });
    EXPECT_EQ(e.where().path, "test/tiny");
    EXPECT_CONTAINS(e.what(), "found 1e-400");
}

TEST(DictionaryErrors, WrongListSizes) {
    const Dictionary d = parse(
        "v2 (1 2);\n"
        "v4 (1 2 3 4);\n"
        "rows3 ((1 2) (3 4) (5 6));\n"
        "shortRow ((1 2) (3));\n");
    const InputError v2 = thrown<InputError>([&] { readVector3(d.lookup("v2")); });
    EXPECT_EQ(v2.where().firstLine, 1);
    EXPECT_CONTAINS(v2.where().path, "test/v2");
    EXPECT_CONTAINS(v2.what(), "found a list of 2 items, expected 3 numbers for a vector (x y z)");
    EXPECT_CONTAINS(thrown<InputError>([&] { readVector3(d.lookup("v4")); }).what(), "found a list of 4 items");
    EXPECT_CONTAINS(thrown<InputError>([&] { readMatrix(d.lookup("rows3"), 2, 2); }).what(),
                    "found 3 rows, expected 2 rows of 2 numbers");
    const InputError row = thrown<InputError>([&] { readMatrix(d.lookup("shortRow"), 2, 2); });
    EXPECT_CONTAINS(row.where().path, "test/shortRow");
    EXPECT_CONTAINS(row.what(), "found a list of 1 items, expected 2 numbers for a matrix row");
}

TEST(DictionaryErrors, TypeMismatches) {
    const Dictionary d = parse("value 1;\nsub { a 1; }\nword surge;\n");
    const InputError notDict = thrown<InputError>([&] { d.subDict("value"); });
    EXPECT_EQ(notDict.where().path, "test/value");
    EXPECT_CONTAINS(notDict.what(), "found the value '1', expected a sub-dictionary");
    EXPECT_CONTAINS(thrown<InputError>([&] { readNumber(d.lookup("sub")); }).what(),
                    "found a sub-dictionary { ... }, expected a value");
    const InputError notNumber = thrown<InputError>([&] { readNumber(d.lookup("word")); });
    EXPECT_EQ(notNumber.where().firstLine, 3);
    EXPECT_CONTAINS(notNumber.what(), "found 'surge', expected a number");
    EXPECT_CONTAINS(thrown<InputError>([&] { readWord(d.lookup("value")); }).what(), "found 1, expected a word");
}

TEST(DictionaryErrors, UnknownKeywordViaAllowOnly) {
    const Dictionary d = parse("float\n{\n    mass 5;\n    masss 6;\n}\n");
    const Dictionary& f = d.subDict("float");
    EXPECT_NO_THROW(f.allowOnly({"mass", "masss"}));
    const InputError e = thrown<InputError>([&] { f.allowOnly({"mass", "inertia"}); });
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().firstLine, 4);
    EXPECT_EQ(e.where().path, "test/float/masss");
    EXPECT_CONTAINS(e.what(), "found the unknown keyword masss, expected one of: mass, inertia");
    const std::vector<std::string> allowed{"mass"};
    EXPECT_CONTAINS(thrown<InputError>([&] { f.allowOnly(allowed); }).what(), "expected one of: mass");
}

TEST(DictionaryErrors, MissingKeywordNamesTheDictionaryAndItsLines) {
    const Dictionary d = parse("a 1;\nfloat\n{\n    mass 5;\n}\n");
    const InputError e = thrown<InputError>([&] { d.subDict("float").lookup("inertia"); });
    EXPECT_EQ(e.where().file, "constant/test");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_EQ(e.where().lastLine, 5);
    EXPECT_CONTAINS(e.what(), "keyword inertia is undefined in dictionary test/float");
    EXPECT_CONTAINS(e.what(), "constant/test:2-5");
}

// ------------------------------------------------------------------------------------------------ limits

TEST(DictionaryLookup, LargeDictionariesFindEveryKeywordAndEveryDuplicate) {
    // past the size at which the keyword index is built (16 entries) and across its rehashes
    std::string s;
    for (int i = 0; i < 5000; ++i) s += "k" + std::to_string(i) + " " + std::to_string(i) + ";\n";
    const Dictionary d = parse(s);
    ASSERT_EQ(d.entries().size(), 5000u);
    for (int i = 0; i < 5000; i += 7) EXPECT_EQ(number(d, "k" + std::to_string(i)), i);
    EXPECT_FALSE(d.has("k5000"));
    EXPECT_FALSE(d.has("k"));
    const InputError e = parseError(s + "k4321 1;\n");
    EXPECT_EQ(e.where().firstLine, 5001);
    EXPECT_CONTAINS(e.what(), "found the keyword k4321 a second time (first at constant/test:4322)");
    // a copy (a $macro, a sub-dictionary copied) keeps a working index
    const Dictionary copy(d);
    EXPECT_EQ(number(copy, "k4999"), 4999);
}

TEST(DictionaryLimits, NestingDeeperThan256IsAnErrorNotACrash) {
    std::string ok, deep;
    for (int i = 0; i < maxNestingDepth; ++i) ok += "a { ";
    ok += "x 1; ";
    for (int i = 0; i < maxNestingDepth; ++i) ok += "} ";
    EXPECT_NO_THROW(parse(ok));
    for (int i = 0; i < 100000; ++i) deep += "a {\n";
    const InputError e = parseError(deep);
    EXPECT_EQ(e.where().firstLine, maxNestingDepth + 1);
    EXPECT_CONTAINS(e.what(), "found a dictionary nested 257 levels deep, expected at most 256 levels");
    const InputError list = parseError("v " + std::string(100000, '(') + ";\n");
    EXPECT_EQ(list.where().path, "test/v");
    EXPECT_CONTAINS(list.what(), "found a list nested 257 levels deep");
}

TEST(DictionaryLimits, MacroExpansionIsBoundedAndNamesTheMacro) {
    std::string s = "l0 (1);\n";
    for (int k = 1; k < 40; ++k)
        s += "l" + std::to_string(k) + " ($l" + std::to_string(k - 1) + " $l" + std::to_string(k - 1) + ");\n";
    const InputError e = parseError(s);
    // T_k tokens in l_k: T_0 = 3, T_k = 2 T_(k-1) + 2; l_k spends 2 T_(k-1): the sum passes 1e6 in l17 (at $l16)
    EXPECT_EQ(e.where().path, "test/l17");
    EXPECT_EQ(e.where().firstLine, 18);
    EXPECT_CONTAINS(e.what(), "found $l16, which makes the macros of this file expand to more than 1000000 tokens");
}

TEST(DictionaryLineEnds, ByteOrderMarkCrAndCrLf) {
    for (const char* eol : {"\n", "\r", "\r\n"}) {
        const std::string e(eol);
        const Dictionary d = parse("\xEF\xBB\xBF// comment" + e + "a 1;" + e + "/* two" + e + "lines */ b 2;" + e +
                                   "s \"x\";" + e + "c" + e + "3;" + e);
        EXPECT_EQ(number(d, "a"), 1);
        EXPECT_EQ(d.lookup("a").firstLine(), 2);
        EXPECT_EQ(d.lookup("b").firstLine(), 4);
        EXPECT_EQ(d.lookup("c").firstLine(), 6);
        EXPECT_EQ(d.lookup("c").lastLine(), 7);
        EXPECT_EQ(d.entries().front().keyword(), "a");  // the byte-order mark is no part of a keyword
    }
    // a string ends at a CR as at a LF: an unclosed one is an error on its own line
    EXPECT_EQ(parseError("a 1;\rs \"open;\rb 2;\r").where().firstLine, 2);
}

TEST(DictionaryInclude, MayNotLeaveTheCase) {
    TempDir dir;
    writeFile(dir / "constant/abs", "#include \"/etc/passwd\"\n");
    writeFile(dir / "constant/up", "a 1;\n#include \"../../outside\"\n");
    writeFile(dir / "outside", "b 2;\n");  // inside the case: constant/../outside is allowed
    writeFile(dir / "constant/in", "#include \"../outside\"\n");
    EXPECT_CONTAINS(thrown<InputError>([&] { parseFile(dir.path(), "constant/abs", "abs"); }).what(),
                    "found #include \"/etc/passwd\", an absolute path");
    const InputError up = thrown<InputError>([&] { parseFile(dir.path(), "constant/up", "up"); });
    EXPECT_EQ(up.where().firstLine, 2);
    EXPECT_CONTAINS(up.what(), "which leaves the case directory");
    EXPECT_EQ(number(parseFile(dir.path(), "constant/in", "in"), "b"), 2);
}

TEST(DictionaryHeader, MalformedHeadersAreErrors) {
    EXPECT_CONTAINS(parseError("FoamFile (1 2);\n").what(), "found FoamFile as a value, expected the header");
    EXPECT_CONTAINS(parseError("FoamFile { format binary; }\n").what(), "found format binary, expected format ascii");
    EXPECT_CONTAINS(parseError("FoamFile { version two; }\n").what(), "found a malformed header entry");
    EXPECT_CONTAINS(parseError("FoamFile { colour red; }\n").what(), "found the unknown keyword colour");
    EXPECT_NO_THROW(
        parse("FoamFile { version 2.0; format ascii; class dictionary; location \"constant\"; object x; }\n"));
}
