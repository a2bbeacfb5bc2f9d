// The settings-file reader under hostile input: duplicate keys, deep nesting, includes of devices
// and of themselves, oversized files. Each gives a ct::Error that says what was wrong and where.
#include <gtest/gtest.h>

#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

using ct::optcon::parseConfigText;
using ct::optcon::readConfigFile;

namespace {
std::string tempDir() {
    char tmpl[] = "/tmp/ct-config-file-XXXXXX";
    return ::mkdtemp(tmpl);
}
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}
std::string errorOf(const std::string& text, bool json = false) {
    try {
        parseConfigText(text, json, "test.info");
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "";
}
std::string fileErrorOf(const std::string& path) {
    try {
        readConfigFile(path);
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(ConfigFile, ReadsInfoAndJsonWithArrays) {
    const auto info = parseConfigText("a 1\nb\n{\n  c \"x y\" ; comment {\n}\n", false, "t.info");
    EXPECT_EQ(info.get<int>("a"), 1);
    EXPECT_EQ(info.get<std::string>("b.c"), "x y");
    // JSON arrays are children with empty keys: repeating those is not a duplicate.
    const auto json = parseConfigText(R"({"v": [1, 2, 3], "w": {"x": "[{"}})", true, "t.json");
    EXPECT_EQ(json.get_child("v").size(), 3u);
    EXPECT_EQ(json.get<std::string>("w.x"), "[{");
}

TEST(ConfigFile, RefusesAKeyGivenTwice) {
    std::string e = errorOf("a 1\nb 2\na 3\n");
    EXPECT_NE(e.find("key 'a' is given more than once"), std::string::npos) << e;
    // The second weights.Q would have been ignored by every reader.
    e = errorOf("term0\n{\n weights\n {\n  Q\n  {\n  }\n  Q\n  {\n  }\n }\n}\n");
    EXPECT_NE(e.find("key 'term0.weights.Q' is given more than once"), std::string::npos) << e;
    e = errorOf(R"({"a": {"b": 1, "b": 2}})", true);
    EXPECT_NE(e.find("key 'a.b' is given more than once"), std::string::npos) << e;
    EXPECT_NE(e.find("test.info"), std::string::npos) << e;
}

TEST(ConfigFile, RefusesDeepNestingBeforeParsing) {
    // 10^5 levels would overflow the stack in Boost's recursive parsers and ptree's destructor.
    std::string deep;
    for (int i = 0; i < 100000; ++i)
        deep += "a\n{\n";
    std::string e = errorOf(deep);
    EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
    EXPECT_NE(e.find("line 130"), std::string::npos) << e;  // the 65th '{' is on line 130
    e = errorOf(std::string(100000, '['), true);
    EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
    // Braces inside strings and comments do not count; 64 levels are fine.
    std::string ok;
    for (int i = 0; i < 64; ++i)
        ok += "a \"{{{{\" ; {{{{\n{\n";
    for (int i = 0; i < 64; ++i)
        ok += "}\n";
    EXPECT_EQ(errorOf(ok), "");
}

TEST(ConfigFile, FollowsIncludesOfRegularFilesOnly) {
    const std::string dir = tempDir();
    const std::string inc = writeFile(dir, "inc.info", "b 2\nc\n{\n d 4\n}\n");
    const std::string main = writeFile(
        dir, "main.info", "a 1\n#include \"" + inc + "\"\nblock\n{\n #include " + inc + "\n}\n");
    const auto tree = readConfigFile(main);
    EXPECT_EQ(tree.get<int>("a"), 1);
    EXPECT_EQ(tree.get<int>("b"), 2);
    EXPECT_EQ(tree.get<int>("c.d"), 4);
    EXPECT_EQ(tree.get<int>("block.c.d"), 4);

    // A device would be read for ever; a FIFO would block.
    std::string e = fileErrorOf(writeFile(dir, "zero.info", "#include \"/dev/zero\"\n"));
    EXPECT_NE(e.find("'/dev/zero' is not a regular file"), std::string::npos) << e;
    EXPECT_NE(e.find("zero.info', line 1"), std::string::npos) << e;
    const std::string fifo = dir + "/fifo.info";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    e = fileErrorOf(writeFile(dir, "fifo-include.info", "#include \"" + fifo + "\"\n"));
    EXPECT_NE(e.find("is not a regular file"), std::string::npos) << e;
    e = fileErrorOf(fifo);
    EXPECT_NE(e.find("is not a regular file"), std::string::npos) << e;
    e = fileErrorOf(dir);
    EXPECT_NE(e.find("is not a regular file"), std::string::npos) << e;

    const std::string self = dir + "/self.info";
    writeFile(dir, "self.info", "a 1\n#include \"" + self + "\"\n");
    e = fileErrorOf(self);
    EXPECT_NE(e.find("includes nested deeper than 8"), std::string::npos) << e;
    e = fileErrorOf(writeFile(dir, "missing.info", "#include \"" + dir + "/nothing.info\"\n"));
    EXPECT_NE(e.find("line 1: #include: cannot open '" + dir + "/nothing.info'"), std::string::npos)
        << e;
    e = fileErrorOf(writeFile(dir, "empty-include.info", "#include\n"));
    EXPECT_NE(e.find("#include without a file name"), std::string::npos) << e;
}

TEST(ConfigFile, ParseErrorsNameTheIncludedFileAndItsLine) {
    const std::string dir = tempDir();
    const std::string bad = writeFile(dir, "bad.info", "x 1\ny\n{\n");  // unclosed block
    const std::string main = writeFile(dir, "main.info", "a 1\nb 2\n#include \"" + bad + "\"\n");
    const std::string e = fileErrorOf(main);
    // The block is left open at the end of the included file: its last line.
    EXPECT_NE(e.find("malformed settings file '" + bad + "' at line 3"), std::string::npos) << e;
    const std::string direct =
        fileErrorOf(writeFile(dir, "direct.info", "a 1\nb\n{\n c 2\n}\n}\n"));
    EXPECT_NE(direct.find("direct.info' at line 6"), std::string::npos) << direct;
}

TEST(ConfigFile, RefusesOversizedFiles) {
    const std::string dir = tempDir();
    std::string e = fileErrorOf(writeFile(dir, "big.info", std::string(5u << 20, ' ')));
    EXPECT_NE(e.find("is larger than 4 MB"), std::string::npos) << e;
    e = errorOf(std::string(5u << 20, ' '));
    EXPECT_NE(e.find("is larger than 4 MB"), std::string::npos) << e;
    // Five includes of a 3.8 MB file: each is allowed, together they are too much.
    std::string lines;
    for (int i = 0; i < 1000; ++i)
        lines += "; " + std::string(3997, 'x') + "\n";
    const std::string part = writeFile(dir, "part.info", lines);
    std::string many;
    for (int i = 0; i < 5; ++i)
        many += "#include \"" + part + "\"\n";
    e = fileErrorOf(writeFile(dir, "many.info", many));
    EXPECT_NE(e.find("with its includes is larger than 16 MB"), std::string::npos) << e;
}
