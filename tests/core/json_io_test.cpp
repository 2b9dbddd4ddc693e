#include <gtest/gtest.h>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"
#include "support/expect_throw.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

TEST(CoreJsonIo, ParsesAVersionedDocument) {
  const JsonDocument document = JsonDocument::parse(
      R"({"format": "scene", "version": 2, "object": {"position": [0.4, 0, 0.2], "scale": 2, "name": "box",
          "fixed": true, "ids": [1, 2, 3], "a/b": {"c~d": 1}}})",
      "scene.json", "scene", 2);
  EXPECT_EQ(document.version(), 2);
  const JsonView object = document.root().at("object");
  EXPECT_EQ(object.pointer(), "/object");
  EXPECT_EQ(object.at("position").vector3(), Eigen::Vector3d(0.4, 0, 0.2));
  EXPECT_EQ(object.at("scale").number(), 2.0);
  EXPECT_EQ(object.at("scale").integer(), 2);
  EXPECT_EQ(object.at("name").string(), "box");
  EXPECT_TRUE(object.at("fixed").boolean());
  EXPECT_EQ(object.at("ids").numbers(), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(object.at("ids").elements()[2].pointer(), "/object/ids/2");
  EXPECT_EQ(object.at("a/b").at("c~d").pointer(), "/object/a~1b/c~0d");
  EXPECT_EQ(object.number_or("density", 1000.0), 1000.0);
  EXPECT_EQ(object.number_or("scale", 1.0), 2.0);
  EXPECT_EQ(object.integer_or("count", 5), 5);
  EXPECT_FALSE(object.boolean_or("hidden", false));
  EXPECT_EQ(object.string_or("name", "x"), "box");
  EXPECT_EQ(object.vector3_or("size", Eigen::Vector3d(1, 2, 3)), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(object.has("name"));
  EXPECT_FALSE(object.has("nope"));
  EXPECT_FALSE(object.find("nope").has_value());
  EXPECT_EQ(object.find("name")->string(), "box");
}

TEST(CoreJsonIo, TypedGettersNameFileAndPointer) {
  const JsonDocument document = JsonDocument::parse(
      R"({"format": "scene", "version": 1, "object": {"position": [0.4, 0], "scale": "big", "n": 2.5,
          "list": [1, "two"]}})",
      "scene.json", "scene", 1);
  const JsonView object = document.root().at("object");
  TG_EXPECT_THROW_WITH(object.at("mesh"), InputError, "scene.json: missing field /object/mesh");
  TG_EXPECT_THROW_WITH(object.at("position").vector3(), InputError, "scene.json: /object/position: expected [x, y, z]");
  TG_EXPECT_THROW_WITH(object.at("scale").number(), InputError, "scene.json: /object/scale: expected a number, found string");
  TG_EXPECT_THROW_WITH(object.number_or("scale", 1), InputError, "scene.json: /object/scale: expected a number");
  TG_EXPECT_THROW_WITH(object.at("n").integer(), InputError, "scene.json: /object/n: expected a whole number");
  TG_EXPECT_THROW_WITH(object.at("n").boolean(), InputError, "scene.json: /object/n: expected true or false");
  TG_EXPECT_THROW_WITH(object.at("n").string(), InputError, "scene.json: /object/n: expected a string");
  TG_EXPECT_THROW_WITH(object.at("list").numbers(), InputError, "scene.json: /object/list/1: expected a number");
  TG_EXPECT_THROW_WITH(object.at("n").elements(), InputError, "scene.json: /object/n: expected an array");
  TG_EXPECT_THROW_WITH(object.at("n").at("x"), InputError, "scene.json: /object/n: expected an object");
  TG_EXPECT_THROW_WITH(object.fail("custom"), InputError, "scene.json: /object: custom");
  TG_EXPECT_THROW_WITH(document.root().fail("top"), InputError, "scene.json: /: top");
}

TEST(CoreJsonIo, SyntaxErrorsGiveLineAndColumn) {
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain("{\n  \"a\": 1,\n  \"b\": tru\n}", "p.json"), InputError,
                       "p.json: line 3 column ");
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain("{\n  \"a\": 1,\n  \"b\": tru\n}", "p.json"), InputError,
                       "invalid JSON: syntax error");
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain("", "empty.json"), InputError, "empty.json: line 1 column 1: invalid JSON");
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain("{\"a\": [1, 2}", "x.json"), InputError, "x.json: line 1 column 12");
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain("{} x", "x.json"), InputError, "x.json: line 1 column 4");
}

TEST(CoreJsonIo, DeepNestingIsRefused) {
  std::string ok(256, '[');
  ok += std::string(256, ']');
  EXPECT_NO_THROW(JsonDocument::parse_plain(ok, "ok.json"));
  std::string deep(257, '[');
  deep += std::string(257, ']');
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain(deep, "deep.json"), InputError,
                       "deep.json: line 1 column 257: JSON nested deeper than 256 levels");
  // A million brackets must not exhaust the stack either.
  TG_EXPECT_THROW_WITH(JsonDocument::parse_plain(std::string(1000000, '['), "bomb.json"), InputError, "bomb.json");
  // Brackets inside strings do not count.
  EXPECT_NO_THROW(JsonDocument::parse_plain("{\"k\": \"" + std::string(1000, '[') + "\\\"\"}", "s.json"));
}

TEST(CoreJsonIo, FormatAndVersionAreChecked) {
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"format": "faces", "version": 1})", "f.json", "scene", 1), InputError,
                       "f.json: /format: expected format \"scene\", found \"faces\"");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"version": 1})", "f.json", "scene", 1), InputError,
                       "f.json: missing field /format");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"format": "scene"})", "f.json", "scene", 1), InputError,
                       "f.json: missing field /version");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"format": "scene", "version": 3})", "f.json", "scene", 2), InputError,
                       "f.json: /version: \"scene\" version 3 is newer than this build reads (up to 2)");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"format": "scene", "version": 0})", "f.json", "scene", 2), InputError,
                       "f.json: /version: expected a version >= 1");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"({"format": "scene", "version": "1"})", "f.json", "scene", 2), InputError,
                       "f.json: /version: expected a whole number");
  TG_EXPECT_THROW_WITH(JsonDocument::parse(R"([1])", "f.json", "scene", 2), InputError, "f.json: /: expected a JSON object");
}

TEST(CoreJsonIo, FormatIsDeterministicAndWriteIsAtomic) {
  Json document = make_document("faces", 1);
  document["zeta"] = 0.1;
  document["alpha"] = to_json(Eigen::Vector3d(1, 2.5, -3));
  document["nested"] = {{"b", 1}, {"a", true}};
  const std::string text = format_json(document);
  EXPECT_EQ(text,
            "{\n  \"alpha\": [\n    1.0,\n    2.5,\n    -3.0\n  ],\n  \"format\": \"faces\",\n  \"nested\": {\n"
            "    \"a\": true,\n    \"b\": 1\n  },\n  \"version\": 1,\n  \"zeta\": 0.1\n}\n");
  testing::TempFolder folder;
  write_json(folder.file("f.json"), document);
  EXPECT_EQ(read_file(folder.file("f.json")), text);
  const JsonDocument read = JsonDocument::read(folder.file("f.json"), "faces", 1);
  EXPECT_EQ(read.json(), document);
  TG_EXPECT_THROW_WITH(JsonDocument::read(folder.file("missing.json"), "faces", 1), InputError,
                       folder.file("missing.json") + ": cannot read");
}

}  // namespace
}  // namespace tg
