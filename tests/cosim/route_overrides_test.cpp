// Crowd keys (crowd.<element>.<id>.<attribute>): what they change in the route files, what SUMO then
// walks, what summary.json records, and what a key that does not apply does. The runs use the ten
// walkers of tests/fixtures/crowd (4 premium + 6 regular departing over 0-10 s, nobody arriving).

#include "cosim/route_overrides.h"
#include "cosim/scenario.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <map>

namespace cosim {
namespace {

using namespace testing;

const std::filesystem::path crowd_scenario = fixture("scenarios/crowd.toml");
const std::filesystem::path crowd_cfg = fixture("crowd/crowd.sumocfg");

CommandResult run_crowd(const std::filesystem::path& out, const std::string& sets) {
  return run_uavcosim("run '" + crowd_scenario.string() + "' --out '" + out.string() + "' --quiet " + sets);
}

std::string load_error(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  try {
    (void)load_scenario(file, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

void expect_contains(const std::string& text, const std::vector<std::string>& phrases) {
  for (const std::string& phrase : phrases) EXPECT_NE(text.find(phrase), std::string::npos) << "want '" << phrase << "' in:\n" << text;
}

// Mean walking speed [m/s] of the persons of `cls` in users.csv, each from its first and last row.
double mean_speed(const std::filesystem::path& users_csv, const std::string& cls) {
  std::map<std::string, std::pair<std::pair<double, double>, std::pair<double, double>>> span;  // id -> ((t0,x0),(t1,x1))
  for (const auto& row : read_csv(users_csv)) {
    if (row[0] == "time_s" || row[2] != cls) continue;
    const std::pair<double, double> at{std::stod(row[0]), std::stod(row[3])};
    auto [it, inserted] = span.try_emplace(row[1], at, at);
    if (!inserted) it->second.second = at;
  }
  double sum = 0.0;
  int n = 0;
  for (const auto& [id, s] : span) {
    const double dt = s.second.first - s.first.first;
    if (dt < 1.0) continue;
    sum += (s.second.second - s.first.second) / dt;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

// --- What SUMO walks ---------------------------------------------------------------------------

TEST(CrowdKeys, APersonFlowNumberSetsHowManyPersonsSumoWalks) {
  const auto base = fresh_dir("crowd-number-base");
  const auto more = fresh_dir("crowd-number-more");
  ASSERT_EQ(run_crowd(base, "").exit_code, 0);
  const CommandResult r = run_crowd(more, "--set crowd.personFlow.premium.number=9");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Every person of both flows departs within [0, 10) s and none arrives by t = 12 s: seen = 4 + 6, then 9 + 6.
  EXPECT_EQ(read_json(base / "summary.json")["persons_seen"], 10);
  const nlohmann::json s = read_json(more / "summary.json");
  EXPECT_EQ(s["persons_seen"], 15);
  EXPECT_EQ(s["final"]["premium"]["users"], 9);
  EXPECT_EQ(s["final"]["regular"]["users"], 6);
}

TEST(CrowdKeys, AVTypeMaxSpeedAddedWhereTheTypeLacksItSlowsItsWalkers) {
  const auto base = fresh_dir("crowd-speed-base");
  const auto slow = fresh_dir("crowd-speed-slow");
  ASSERT_EQ(run_crowd(base, "").exit_code, 0);
  ASSERT_EQ(run_crowd(slow, "--set crowd.vType.regular.maxSpeed=0.5").exit_code, 0);
  // SUMO's pedestrian default is 1.39 m/s (less its dawdling); with maxSpeed 0.5 no walker is faster
  // than 0.5 x its speed factor (mean 1, speedDev 0.1).
  const double base_speed = mean_speed(base / "users.csv", "regular");
  const double slow_speed = mean_speed(slow / "users.csv", "regular");
  EXPECT_GT(base_speed, 1.0);
  EXPECT_LT(slow_speed, 0.6);
  EXPECT_GT(slow_speed, 0.25);
  // The premium type keeps its own 1.3 m/s.
  EXPECT_NEAR(mean_speed(slow / "users.csv", "premium"), mean_speed(base / "users.csv", "premium"), 0.05);
}

// --- The written files ----------------------------------------------------------------------------

TEST(CrowdKeys, TheWrittenFileLoadsInPlainSumoAndTheOriginalIsUnchanged) {
  const std::string original = read_text(fixture("crowd/flows.rou.xml"));
  const auto out = fresh_dir("crowd-plain-sumo");
  ASSERT_EQ(run_crowd(out, "--set crowd.personFlow.regular.number=3").exit_code, 0);
  EXPECT_EQ(read_text(fixture("crowd/flows.rou.xml")), original);
  const auto written = out / "crowd/flows.rou.xml";
  ASSERT_TRUE(std::filesystem::exists(written));
  EXPECT_FALSE(std::filesystem::exists(out / "crowd/types.add.xml"));  // only the files that change
  const auto persons = out / "persons.xml";
  const std::string command = "sumo -c '" + crowd_cfg.string() + "' --route-files '" + written.string() +
                              "' --end 12 --person-summary-output '" + persons.string() + "' >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  // SUMO loaded 4 premium and the 3 regular walkers of the written file.
  expect_contains(read_text(persons), {"time=\"11.90\" loaded=\"7\""});
}

TEST(CrowdKeys, TheWrittenFileIsTheOriginalWithOnlyTheKeysAttributesChanged) {
  const auto out = fresh_dir("crowd-only-the-attribute");
  ASSERT_EQ(run_crowd(out, "--set crowd.personFlow.regular.number=3 --set crowd.personFlow.premium.begin=0.5").exit_code, 0);
  std::string expected = read_text(fixture("crowd/flows.rou.xml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"begin=\"0\" end=\"10\" number=\"4\"", "begin=\"0.5\" end=\"10\" number=\"4\""},
           {"number=\"6\"", "number=\"3\""}}) {
    const auto at = expected.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    expected.replace(at, from.size(), to);
  }
  EXPECT_EQ(read_text(out / "crowd/flows.rou.xml"), expected);  // comments, declaration, layout kept
}

TEST(CrowdKeys, TheSameScenarioTwiceGivesByteIdenticalWrittenFilesAndOutputs) {
  const auto a = fresh_dir("crowd-determinism-a");
  const auto b = fresh_dir("crowd-determinism-b");
  const std::string sets = "--set crowd.personFlow.premium.number=7 --set crowd.vType.regular.maxSpeed=0.8";
  ASSERT_EQ(run_crowd(a, sets).exit_code, 0);
  ASSERT_EQ(run_crowd(b, sets).exit_code, 0);
  for (const char* name : {"crowd/flows.rou.xml", "crowd/types.add.xml", "users.csv", "timeseries.csv"}) {
    const std::string first = read_text(a / name);
    EXPECT_FALSE(first.empty()) << name;
    EXPECT_EQ(first, read_text(b / name)) << name;
  }
}

TEST(CrowdKeys, AGzRouteFileIsOverriddenAndWrittenUncompressed) {
  const auto dir = fresh_dir("crowd-gz");
  const std::string toml = read_text(crowd_scenario);
  const std::string config = "\"../crowd/crowd.sumocfg\"";
  const auto at = toml.find(config);
  ASSERT_NE(at, std::string::npos);
  std::string gz_config = "\"";
  gz_config += fixture("crowd/crowd-gz.sumocfg").string();
  gz_config += '"';
  const auto scenario = write_file(dir, "gz.toml", std::string(toml).replace(at, config.size(), gz_config));
  const auto out = dir / "out";
  const CommandResult r = run_uavcosim("run '" + scenario.string() + "' --out '" + out.string() +
                                       "' --quiet --set crowd.personFlow.regular.number=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["persons_seen"], 6);
  ASSERT_EQ(s["crowd_overrides"].size(), 1u);
  EXPECT_EQ(s["crowd_overrides"][0]["file"], "packed.rou.xml.gz");
  EXPECT_EQ(s["crowd_overrides"][0]["written"], "crowd/packed.rou.xml");
  EXPECT_EQ(read_text(out / "crowd/packed.rou.xml").rfind("<?xml", 0), 0u);  // plain XML
}

TEST(CrowdKeys, ARunWithoutCrowdKeysRemovesTheCrowdFolderAnEarlierRunLeft) {
  const auto out = fresh_dir("crowd-stale");
  ASSERT_EQ(run_crowd(out, "--set crowd.personFlow.premium.number=5 --set run.duration_s=1").exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(out / "crowd/flows.rou.xml"));
  ASSERT_EQ(run_crowd(out, "--set run.duration_s=1").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "crowd"));  // its SUMO did not load them
  EXPECT_EQ(read_json(out / "summary.json")["crowd_overrides"], nlohmann::json::array());
}

// --- summary.json and the resolved configuration --------------------------------------------------

TEST(CrowdKeys, TheSummaryRecordsEveryOverrideWithItsFileAndPreviousValue) {
  const auto out = fresh_dir("crowd-summary");
  ASSERT_EQ(run_crowd(out, "--set crowd.personFlow.premium.number=5 --set crowd.vType.regular.maxSpeed=0.8").exit_code, 0);
  const nlohmann::json s = read_json(out / "summary.json");
  const nlohmann::json expected = nlohmann::json::parse(R"([
    {"key": "crowd.personFlow.premium.number", "value": "5", "file": "flows.rou.xml",
     "written": "crowd/flows.rou.xml", "previous": "4"},
    {"key": "crowd.vType.regular.maxSpeed", "value": "0.8", "file": "types.add.xml",
     "written": "crowd/types.add.xml", "previous": null}])");
  EXPECT_EQ(s["crowd_overrides"], expected);
  EXPECT_EQ(s["config"]["crowd"], nlohmann::json::parse(R"({"personFlow": {"premium": {"number": "5"}},
                                                              "vType": {"regular": {"maxSpeed": "0.8"}}})"));
}

TEST(CrowdKeys, ACrowdTableInTheScenarioFileWorksAndTheLastSetWinsOverIt) {
  const auto dir = fresh_dir("crowd-toml");
  const auto file = write_file(dir, "s.toml",
                               "[sumo]\nconfig = \"" + crowd_cfg.string() +
                                   "\"\n[crowd]\npersonFlow.premium.number = 7\nvType.regular.maxSpeed = 0.8\n"
                                   "vType.regular.jmDriveAfterRedTime = 300.0\n");
  const Scenario from_file = load_scenario(file);
  EXPECT_EQ(from_file.resolved()["crowd"]["personFlow"]["premium"]["number"], "7");
  EXPECT_EQ(from_file.resolved()["crowd"]["vType"]["regular"]["maxSpeed"], "0.8");
  EXPECT_EQ(from_file.resolved()["crowd"]["vType"]["regular"]["jmDriveAfterRedTime"], "300");  // shortest float text
  const Scenario s = load_scenario(file, {"crowd.personFlow.premium.number=8", "crowd.personFlow.premium.number=9"});
  ASSERT_EQ(s.crowd.size(), 3u);
  EXPECT_EQ(s.resolved()["crowd"]["personFlow"]["premium"]["number"], "9");
  EXPECT_EQ(s.crowd[0].where, "--set crowd.personFlow.premium.number=9");
  ASSERT_EQ(s.crowd_changes.size(), 3u);
  EXPECT_EQ(s.crowd_changes[0].value, "9");
  EXPECT_EQ(s.crowd_changes[0].previous, "4");
  // And the file the run writes says 9.
  CrowdDocuments documents(crowd_cfg, sumo_input_files(crowd_cfg));
  (void)documents.apply(s.crowd);
  const std::vector<std::string> args = write_crowd_files(documents, dir / "out");
  expect_contains(read_text(dir / "out/crowd/flows.rou.xml"), {"number=\"9\""});
  EXPECT_EQ(args, (std::vector<std::string>{"--route-files", (dir / "out/crowd/flows.rou.xml").string(), "--additional-files",
                                            (dir / "out/crowd/types.add.xml").string()}));
}

// --- Keys that do not apply -----------------------------------------------------------------------

TEST(CrowdKeys, AMissingIdIsRefusedByTheBinaryNamingFilesKeyAndIdsAndNothingIsWritten) {
  const auto out = scratch_root() / "crowd-missing-id";
  std::filesystem::remove_all(out);
  const CommandResult r = run_crowd(out, "--set crowd.personFlow.vip.number=3");
  EXPECT_NE(r.exit_code, 0);
  expect_contains(r.output, {"--set crowd.personFlow.vip.number=3", "no <personFlow id=\"vip\">", "flows.rou.xml",
                             "types.add.xml", "crowd.sumocfg", "ids there: premium, regular"});
  EXPECT_FALSE(std::filesystem::exists(out));  // not even the folder
}

TEST(CrowdKeys, AMissingElementInTheFileNamesItsLineAndTheTagsThatExist) {
  const auto dir = fresh_dir("crowd-missing-element");
  const auto file = write_file(dir, "s.toml", "[sumo]\nconfig = \"" + crowd_cfg.string() + "\"\n[crowd]\nvehicle.car.speed = 3\n");
  expect_contains(load_error(file, {}), {"s.toml:4:", "crowd.vehicle.car.speed", "no <vehicle id=\"car\">", "flows.rou.xml",
                                         "elements with ids there: personFlow, vType"});
}

TEST(CrowdKeys, MalformedKeysAndValuesAreRefusedWithTheKey) {
  const auto dir = fresh_dir("crowd-malformed");
  const auto file = write_file(dir, "s.toml", "[sumo]\nconfig = \"" + crowd_cfg.string() + "\"\n");
  expect_contains(load_error(file, {"crowd.vType.regular=3"}), {"--set crowd.vType.regular=3", "crowd.<element>.<id>.<attribute>"});
  expect_contains(load_error(file, {"crowd.vType..maxSpeed=3"}), {"crowd.vType..maxSpeed", "non-empty"});
  expect_contains(load_error(file, {"crowd.vType.regular.id=x"}), {"crowd.vType.regular.id", "cannot be changed"});
  expect_contains(load_error(file, {"crowd.vType.regular.maxSpeed=[1, 2]"}), {"crowd.vType.regular.maxSpeed", "must be"});
  const auto shallow = write_file(dir, "t.toml", "[sumo]\nconfig = \"" + crowd_cfg.string() + "\"\n[crowd]\nvType.regular = 3\n");
  expect_contains(load_error(shallow, {}), {"t.toml:4:", "crowd.vType.regular", "crowd.<element>.<id>.<attribute>"});
}

TEST(CrowdKeys, AMisspeltAttributeIsRefusedNamingTheElementWhatItKnowsTheClosestAndTheSchema) {
  // SUMO 1.15 walks the file's 4 premium users without a word about "numbr": the key must not pass.
  const auto dir = fresh_dir("crowd-misspelt");
  const auto file = write_file(dir, "s.toml", "[sumo]\nconfig = \"" + crowd_cfg.string() + "\"\n");
  const std::string error = load_error(file, {"crowd.personFlow.premium.numbr=300"});
  expect_contains(error, {"--set crowd.personFlow.premium.numbr=300", "does not know the attribute 'numbr' of <personFlow>",
                          "did you mean number?", "begin, ", "personsPerHour", "routes_file.xsd"});
  expect_contains(load_error(file, {"crowd.vType.regular.maxspeed=1"}), {"did you mean maxSpeed?"});
  // Far from every attribute: no guess, still the list.
  const std::string far = load_error(file, {"crowd.vType.regular.wingspan=1"});
  expect_contains(far, {"'wingspan' of <vType>", "maxSpeed"});
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(CrowdKeys, AMisspeltAttributeStopsTheBinaryBeforeAnythingRuns) {
  const auto out = scratch_root() / "crowd-misspelt-run";
  std::filesystem::remove_all(out);
  const CommandResult r = run_crowd(out, "--set crowd.personFlow.premium.numbr=300");
  EXPECT_NE(r.exit_code, 0) << r.output;
  expect_contains(r.output, {"numbr", "did you mean number?"});
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}

TEST(CrowdKeys, StaticUsersWithACrowdKeyAreRefused) {
  expect_contains(load_error(fixture("static/four.toml"), {"crowd.vType.regular.maxSpeed=1"}),
                  {"--set crowd.vType.regular.maxSpeed=1", "[users] source = \"static\""});
}

TEST(CrowdKeys, ExtraArgsThatSetTheRouteFilesAreRefusedWithACrowdKey) {
  expect_contains(load_error(crowd_scenario, {"sumo.extra_args=[\"--route-files\", \"x.rou.xml\"]", "crowd.vType.regular.maxSpeed=1"}),
                  {"[sumo] extra_args", "--route-files", "crowd.vType.regular.maxSpeed"});
}

// --- The documents, without SUMO --------------------------------------------------------------------

TEST(CrowdDocuments, AnUnchangedFileWouldBeWrittenBackByteForByte) {
  for (const char* cfg : {"crowd/crowd.sumocfg", "crowd/crowd-gz.sumocfg"}) {
    CrowdDocuments documents(fixture(cfg), sumo_input_files(fixture(cfg)));
    for (std::size_t i = 0; i < documents.files().size(); ++i) {
      const auto& path = documents.files()[i].path;
      const std::string original = path.extension() == ".gz" ? read_text(fixture("crowd/flows.rou.xml")) : read_text(path);
      EXPECT_EQ(documents.text(i), original) << path;
      EXPECT_FALSE(documents.changed(i));
    }
  }
  EXPECT_TRUE(write_crowd_files(CrowdDocuments(crowd_cfg, sumo_input_files(crowd_cfg)), scratch_root() / "never").empty());
  EXPECT_FALSE(std::filesystem::exists(scratch_root() / "never"));
}

TEST(CrowdDocuments, ListsSplitAtCommasOnlyAsSumoDoesAndResolveAgainstTheConfigsFolder) {
  const auto dir = fresh_dir("crowd-lists");
  const auto cfg = write_file(dir, "c.sumocfg",
                              "<configuration><input><route-files value=\" a.rou.xml , sub/b.rou.xml\"/>"
                              "<additional-files value=\"c d.add.xml\"/></input></configuration>");
  const std::vector<SumoInputFile> files = sumo_input_files(cfg);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].listed, "a.rou.xml");
  EXPECT_EQ(files[1].path, dir / "sub/b.rou.xml");
  EXPECT_EQ(files[1].option, "route-files");
  EXPECT_EQ(files[2].listed, "c d.add.xml");  // SUMO 1.15 does not split at blanks
  EXPECT_EQ(files[2].option, "additional-files");
}

TEST(CrowdDocuments, AnIdInTwoFilesIsChangedInEachAndSharedNamesAreKeptApart) {
  const auto dir = fresh_dir("crowd-duplicates");
  std::filesystem::create_directories(dir / "x");
  const std::string types = "<additional><vType id=\"slow\" maxSpeed=\"1\"/></additional>\n";
  write_file(dir, "t.add.xml", types);
  write_file(dir / "x", "t.add.xml", types);
  const auto cfg = write_file(dir, "c.sumocfg", "<configuration><additional-files value=\"t.add.xml,x/t.add.xml\"/></configuration>");
  CrowdDocuments documents(cfg, sumo_input_files(cfg));
  const std::vector<CrowdChange> changes = documents.apply({{"vType", "slow", "maxSpeed", "0.4", "--set"}});
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].file, "t.add.xml");
  EXPECT_EQ(changes[0].written, "crowd/t.add.xml");
  EXPECT_EQ(changes[1].file, "x/t.add.xml");
  EXPECT_EQ(changes[1].written, "crowd/2-t.add.xml");
  EXPECT_EQ(changes[1].previous, "1");
  EXPECT_EQ(documents.text(1), "<additional><vType id=\"slow\" maxSpeed=\"0.4\"/></additional>\n");
}

TEST(CrowdDocuments, RelativeIncludesAndOutputPathsStillNameTheOriginalsFiles) {
  const auto dir = fresh_dir("crowd-paths");
  write_file(dir, "inner.add.xml", "<additional><vType id=\"t\" vClass=\"pedestrian\"/></additional>\n");
  write_file(dir, "outer.add.xml",
             "<additional><include href=\"inner.add.xml\"/><vType id=\"u\" vClass=\"pedestrian\"/>"
             "<edgeData id=\"d\" file=\"data.xml\"/><edgeData id=\"e\" file=\"NUL\"/></additional>\n");
  const auto cfg = write_file(dir, "c.sumocfg", "<configuration><additional-files value=\"outer.add.xml\"/></configuration>");
  CrowdDocuments documents(cfg, sumo_input_files(cfg));
  (void)documents.apply({{"vType", "u", "maxSpeed", "0.5", "--set"}});
  expect_contains(documents.text(0), {"href=\"" + (dir / "inner.add.xml").string() + "\"",
                                      "file=\"" + (dir / "data.xml").string() + "\"", "file=\"NUL\""});
}

}  // namespace
}  // namespace cosim

namespace cosim {
namespace {

using namespace testing;

// --- SUMO's schemas ------------------------------------------------------------------------------

TEST(SumoSchema, SumosOwnSchemasAreFoundWithoutSumoHomeAndKnowTheCrowdsAttributes) {
  const std::filesystem::path dir = sumo_schema_dir();
  ASSERT_FALSE(dir.empty()) << "no SUMO data/xsd found";
  const SumoSchema& schema = sumo_input_schema();
  ASSERT_FALSE(schema.files.empty());
  // personFlow's own attributes and those of its base type (personBaseType, an xsd:extension).
  for (const char* a : {"number", "begin", "end", "period", "perHour", "type", "departPos", "id"})
    EXPECT_EQ(schema.attributes.at("personFlow").count(a), 1u) << a;
  for (const char* a : {"maxSpeed", "speedDev", "color", "vClass", "jmCrossingGap"}) EXPECT_EQ(schema.attributes.at("vType").count(a), 1u) << a;
  for (const char* e : {"person", "vehicle", "flow", "trip", "route", "walk", "param"}) EXPECT_FALSE(schema.attributes.at(e).empty()) << e;
  EXPECT_EQ(schema.attributes.at("param").count("key"), 1u);
  EXPECT_EQ(schema.attributes.at("personFlow").count("numbr"), 0u);
}

TEST(SumoSchema, AttributesComeFromNamedAndInlineTypesExtensionsGroupsAndIncludes) {
  const auto dir = fresh_dir("schema-reader");
  write_file(dir, "base.xsd", R"(<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:attributeGroup name="common"><xs:attribute name="colour"/><xs:attributeGroup ref="inner"/></xs:attributeGroup>
  <xs:attributeGroup name="inner"><xs:attribute name="depth"/></xs:attributeGroup>
  <xs:complexType name="baseType"><xs:sequence><xs:element name="child"><xs:complexType><xs:attribute name="own"/></xs:complexType></xs:element></xs:sequence>
    <xs:attribute name="id"/><xs:attributeGroup ref="common"/></xs:complexType>
  <xs:complexType name="loopType"><xs:complexContent><xs:extension base="loopType"><xs:attribute name="l"/></xs:extension></xs:complexContent></xs:complexType>
</xs:schema>)");
  const auto root = write_file(dir, "root.xsd", R"(<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:include schemaLocation="base.xsd"/>
  <xs:element name="thing" type="thingType"/>
  <xs:element name="open"><xs:complexType><xs:anyAttribute/></xs:complexType></xs:element>
  <xs:element name="loop" type="loopType"/>
  <xs:complexType name="thingType"><xs:complexContent><xs:extension base="baseType"><xs:attribute name="size"/></xs:extension></xs:complexContent></xs:complexType>
</xs:schema>)");
  const SumoSchema schema = read_sumo_schema({root});
  EXPECT_EQ(schema.files.size(), 2u);
  EXPECT_EQ(schema.attributes.at("thing"), (std::set<std::string>{"colour", "depth", "id", "size"}));
  EXPECT_EQ(schema.attributes.at("child"), (std::set<std::string>{"own"}));  // not thing's: a child's own
  EXPECT_EQ(schema.attributes.at("loop"), (std::set<std::string>{"l"}));     // a base type that is itself
  EXPECT_EQ(schema.any_attribute, (std::set<std::string>{"open"}));
  EXPECT_THROW((void)read_sumo_schema({dir / "missing.xsd"}), CrowdOverrideError);
}

TEST(SumoSchema, AnElementNoSchemaDeclaresIsChangedUnchecked) {
  const auto dir = fresh_dir("schema-unknown-element");
  write_file(dir, "t.add.xml", "<additional><gadget id=\"g\" size=\"1\"/></additional>\n");
  const auto cfg = write_file(dir, "c.sumocfg", "<configuration><additional-files value=\"t.add.xml\"/></configuration>");
  CrowdDocuments documents(cfg, sumo_input_files(cfg));
  EXPECT_EQ(documents.apply({{"gadget", "g", "weight", "2", "--set"}}).size(), 1u);
  EXPECT_EQ(documents.text(0), "<additional><gadget id=\"g\" size=\"1\" weight=\"2\"/></additional>\n");
}

TEST(SumoSchema, TheClosestNameIsAnEditOrTwoAwayIgnoringCase) {
  const std::set<std::string> known{"begin", "end", "number", "period", "maxSpeed"};
  EXPECT_EQ(closest_name("numbr", known), "number");
  EXPECT_EQ(closest_name("MAXSPEED", known), "maxSpeed");
  EXPECT_EQ(closest_name("bgein", known), "begin");
  EXPECT_EQ(closest_name("wingspan", known), "");
}

}  // namespace
}  // namespace cosim
