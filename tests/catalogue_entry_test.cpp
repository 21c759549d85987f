// A scenario's catalogue name resolved from data/motors.yaml by parsing that entry alone
// (internal::motors_file_entry): the same motor or gearbox as the whole file gives, its lines
// where the file has them, and the whole catalogue for a name the small file lacks.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/model_io.hpp"
#include "io/strict_yaml.hpp"

namespace cdpr {
namespace {

std::string motors_text() {
  return io::read_text_file(std::string(CDPR_SOURCE_DIR) + "/data/motors.yaml");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CatalogueEntry, EveryEntryAloneReadsAsInTheWholeFile) {
  const std::string text = motors_text();
  const io::Catalogue full = io::parse_catalogue(text, "builtin:data/motors.yaml");
  ASSERT_GE(full.motors.size(), 3U);
  ASSERT_GE(full.gearboxes.size(), 3U);
  const std::vector<std::string> file = lines(text);
  const auto check = [&](const char* section, const std::string& id) {
    const std::string one = io::internal::motors_file_entry(text, section, id);
    ASSERT_FALSE(one.empty()) << id;
    // every line kept is the file's line at the same number; the others are empty
    const std::vector<std::string> kept = lines(one);
    ASSERT_EQ(kept.size(), file.size()) << id;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (kept[k].empty() || kept[k].ends_with(": {}")) continue;
      EXPECT_EQ(kept[k], file[k]) << id << " line " << k + 1;
    }
    const io::Catalogue alone = io::parse_catalogue(one, "builtin:data/motors.yaml");
    EXPECT_EQ(alone.motors.size() + alone.gearboxes.size(), 1U) << id;
    io::internal::ReadContext context("scenario.yaml");
    std::string label;
    if (std::string(section) == "motors") {
      ASSERT_EQ(alone.motors.count(id), 1U);
      EXPECT_EQ(io::motor_to_json(alone.motors.at(id)), io::motor_to_json(full.motors.at(id)));
      const auto m = io::internal::read_motor_reference(context, YAML::Node(id), "motor", label);
      ASSERT_TRUE(m.has_value());
      EXPECT_EQ(io::motor_to_json(*m), io::motor_to_json(full.motors.at(id)));
    } else {
      ASSERT_EQ(alone.gearboxes.count(id), 1U);
      EXPECT_EQ(io::gearbox_to_json(alone.gearboxes.at(id)),
                io::gearbox_to_json(full.gearboxes.at(id)));
      const auto g =
          io::internal::read_gearbox_reference(context, YAML::Node(id), "gearbox", label);
      ASSERT_TRUE(g.has_value());
      EXPECT_EQ(io::gearbox_to_json(*g), io::gearbox_to_json(full.gearboxes.at(id)));
    }
  };
  for (const auto& [id, motor] : full.motors) check("motors", id);
  for (const auto& [id, gearbox] : full.gearboxes) check("gearboxes", id);
}

TEST(CatalogueEntry, AnEntryErrorKeepsItsLineInTheFile) {
  // a broken value inside one entry: the error names the line the whole file has it on
  std::string text = motors_text();
  const std::string key = "\n  hfuc-14-50:\n";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t ratio = text.find("ratio:", at);
  ASSERT_NE(ratio, std::string::npos);
  text.insert(ratio, "unknown_key: 1\n    ");
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(ratio), '\n');
  const std::string one = io::internal::motors_file_entry(text, "gearboxes", "hfuc-14-50");
  try {
    (void)io::parse_catalogue(one, "builtin:data/motors.yaml");
    FAIL() << "the unknown key was accepted";
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("builtin:data/motors.yaml:" + std::to_string(line) + ":"),
              std::string::npos)
        << e.what();
  }
}

TEST(CatalogueEntry, NamesTheSmallFileLacksComeFromTheWholeCatalogue) {
  const std::string text = motors_text();
  EXPECT_TRUE(io::internal::motors_file_entry(text, "motors", "no-such-motor").empty());
  // a gearbox id is not a motor entry, and the reverse
  EXPECT_TRUE(io::internal::motors_file_entry(text, "motors", "hfuc-14-50").empty());
  EXPECT_TRUE(io::internal::motors_file_entry(text, "gearboxes", "heinzmann-sl100f").empty());
  // a motor of data/actuator-catalogue.yaml only
  const std::string maxon = "maxon-RE40-150W-24V-148867";
  ASSERT_EQ(io::builtin_catalogue().motors.count(maxon), 1U);
  io::internal::ReadContext context("scenario.yaml");
  std::string label;
  const auto m = io::internal::read_motor_reference(context, YAML::Node(maxon), "motor", label);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(io::motor_to_json(*m), io::motor_to_json(io::builtin_catalogue().motors.at(maxon)));
  // an unknown name still lists what is known, from the whole catalogue
  const auto none =
      io::internal::read_motor_reference(context, YAML::Node("no-such-motor"), "motor", label);
  EXPECT_FALSE(none.has_value());
  try {
    context.throw_if_errors();
    FAIL() << "no error for an unknown motor";
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(maxon), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("heinzmann-sl100f"), std::string::npos);
  }
}

}  // namespace
}  // namespace cdpr
