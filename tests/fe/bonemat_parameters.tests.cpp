// py_bonemat_abaqus parameter files and our JSON: values and errors.
#include "vakhum/fe/bonemat_parameters.h"

#include <gtest/gtest.h>

#include "../test_support/expect_error.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

// py_bonemat_abaqus's example_parameters.txt in substance (comments, indented
// keys, a triple correction that is switched off, the ignore list).
const char* const example = R"(## parameters.txt
    # integration = None # equivalent to BoneMat V1
    integration = E      # equivalent to BoneMat V3
    gapValue = 1
    groupingDensity = max
    intSteps = 4
    ignore = ACL; pin
    rhoQCTa = 1.3152
    rhoQCTb = 0.6944
    calibrationCorrect = False
    numCTparam = triple
    rhoThresh1 = 0
    numEparam = single
    Ea1 = 0
    Eb1 = 0.0105
    Ec1 = 2.29
    minVal = 0.000001
    poisson = 0.35
)";

TEST(BonematParameters, py_bonemat_example_parameters_read_with_their_meanings) {
  const BonematParameterFile p = parse_bonemat_parameters(example, "params.txt");
  const BonematOptions& o = p.options;
  EXPECT_EQ(o.method, BonematMethod::v3_modulus_integration);
  EXPECT_EQ(o.gap, 1.0);
  EXPECT_EQ(o.grouping, GroupDensity::max);
  EXPECT_EQ(o.steps, 4u);
  EXPECT_EQ(o.relations.calibration.a, 1.3152);
  EXPECT_EQ(o.relations.calibration.b, 0.6944);
  EXPECT_FALSE(o.relations.ash_correction);
  EXPECT_EQ(o.relations.elasticity.intervals, 1u);
  EXPECT_EQ(o.relations.elasticity.relations[0].b, 0.0105);
  EXPECT_EQ(o.relations.elasticity.relations[0].c, 2.29);
  EXPECT_EQ(o.min_modulus, 1e-6);
  EXPECT_EQ(o.poisson_ratio, 0.35);
  EXPECT_EQ(p.ignored_parts, (std::vector<std::string>{"ACL", "pin"}));
}

TEST(BonematParameters, triple_sets_and_the_correction_are_read_per_interval) {
  const BonematParameterFile p = parse_bonemat_parameters(
      "integration = None\ncalibrationCorrect = True\nnumCTparam = triple\nrhoThresh1 = 0.2\nrhoThresh2 = 0.9\n"
      "rhoAsha1 = 0.1\nrhoAshb1 = 1.1\nrhoAsha2 = 0.2\nrhoAshb2 = 1.2\nrhoAsha3 = 0.3\nrhoAshb3 = 1.3\n"
      "numEparam = triple\nEthresh1 = 0.3\nEthresh2 = 0.6\nEa1 = 1\nEb1 = 2\nEc1 = 3\nEa2 = 4\nEb2 = 5\nEc2 = 6\n"
      "Ea3 = 7\nEb3 = 8\nEc3 = 9\n",
      "p.txt");
  const BoneDensityRelations& r = p.options.relations;
  EXPECT_EQ(p.options.method, BonematMethod::v1_hu_average);
  EXPECT_TRUE(r.ash_correction);
  EXPECT_EQ(r.correction.intervals, 3u);
  EXPECT_EQ(r.correction.threshold2, 0.9);
  EXPECT_EQ(r.correction.relations[2].b, 1.3);
  EXPECT_EQ(r.elasticity.intervals, 3u);
  EXPECT_EQ(r.elasticity.threshold1, 0.3);
  EXPECT_EQ(r.elasticity.relations[1].c, 6);
  EXPECT_EQ(r.elasticity.relations[2].a, 7);
  // Left out: our defaults.
  EXPECT_EQ(p.options.gap, 1.0);
  EXPECT_EQ(p.options.poisson_ratio, 0.3);
  EXPECT_EQ(r.calibration.a, -0.021075);
}

// The message of the ParseError that parsing `text` throws.
std::string error_of(const std::string& text) {
  return test::parse_error_message([&] { parse_bonemat_parameters(text, "params.txt"); });
}

TEST(BonematParameters, malformed_lines_unknown_keys_and_bad_values_name_file_and_line) {
  EXPECT_EQ(error_of("# c\ngapValue 1\n"), "params.txt:2: expected `key = value`, found 'gapValue 1'");
  EXPECT_EQ(error_of("gapvalue = 1\n").rfind("params.txt:1: unknown key 'gapvalue'", 0), 0u);
  EXPECT_EQ(error_of("\n\ngapValue = one\n"), "params.txt:3: gapValue: expected a number, found 'one'");
  EXPECT_EQ(error_of("integration = V2\n"), "params.txt:1: integration: expected None or HU or E, found 'V2'");
  EXPECT_EQ(error_of("intSteps = 2.5\n"), "params.txt:1: intSteps: expected an integer from 1 to 100, found '2.5'");
  EXPECT_EQ(error_of("poisson = 0.3\npoisson = 0.35\n"), "params.txt:2: poisson: already set on line 1");
  EXPECT_EQ(error_of("numEparam = triple\nEa1 = 0\nEb1 = 1\nEc1 = 1\n"),
            "params.txt:1: numEparam = triple needs Ea2");
  EXPECT_EQ(error_of("rhoQCTa = 1\n"), "params.txt:1: the calibration rhoQCT = a + b HU needs rhoQCTb");
  EXPECT_EQ(error_of("gapValue =\n"), "params.txt:1: gapValue: expected a value after '='");
}

TEST(BonematParameters, our_json_sets_every_parameter) {
  const BonematOptions o = parse_bonemat_json(R"({
    "method": "v3", "steps": 3, "gap": 50, "grouping": "max", "max_materials": 200, "poisson": 0.32,
    "min_modulus": 0.01, "calibration": {"a": 0.1, "b": 0.002},
    "ash_correction": {"relations": [{"a": 0.05, "b": 0.9}]},
    "elasticity": {"thresholds": [0.3, 0.6], "relations": [{"a": 1, "b": 2, "c": 3}, {"b": 5}, {"c": 2}]}
  })",
                                              "map.json");
  EXPECT_EQ(o.method, BonematMethod::v3_modulus_integration);
  EXPECT_EQ(o.steps, 3u);
  EXPECT_EQ(o.gap, 50);
  EXPECT_EQ(o.grouping, GroupDensity::max);
  EXPECT_EQ(o.max_materials, 200u);
  EXPECT_EQ(o.poisson_ratio, 0.32);
  EXPECT_EQ(o.min_modulus, 0.01);
  EXPECT_EQ(o.relations.calibration.b, 0.002);
  EXPECT_TRUE(o.relations.ash_correction);
  EXPECT_EQ(o.relations.correction.intervals, 1u);
  EXPECT_EQ(o.relations.correction.relations[0].b, 0.9);
  EXPECT_EQ(o.relations.elasticity.intervals, 3u);
  EXPECT_EQ(o.relations.elasticity.threshold2, 0.6);
  EXPECT_EQ(o.relations.elasticity.relations[1].a, 0);  // a member left out: a = 0, b = 1, c = 1
  EXPECT_EQ(o.relations.elasticity.relations[1].b, 5);
  EXPECT_EQ(o.relations.elasticity.relations[2].b, 1);
  EXPECT_EQ(o.relations.elasticity.relations[2].c, 2);
}

std::string json_error_of(const std::string& text) {
  return test::parse_error_message([&] { parse_bonemat_json(text, "map.json"); });
}

TEST(BonematParameters, json_errors_name_the_member_or_the_line) {
  EXPECT_EQ(json_error_of("{\"gap\": -1}"), "map.json: gap: expected a gap >= 0 MPa");
  EXPECT_EQ(json_error_of("{\"gaps\": 1}").rfind("map.json: gaps: unknown member", 0), 0u);
  EXPECT_EQ(json_error_of("{\"method\": \"v4\"}"), "map.json: method: expected \"v1\" or \"v2\" or \"v3\", found \"v4\"");
  EXPECT_EQ(json_error_of("{\"elasticity\": {\"relations\": [{}, {}]}}"),
            "map.json: elasticity.relations: expected an array of 1 or 3 relations");
  EXPECT_EQ(json_error_of("{\"elasticity\": {\"relations\": [{\"c\": \"x\"}]}}"),
            "map.json: elasticity.relations[0].c: expected a number, found \"x\"");
  EXPECT_EQ(json_error_of("{\"elasticity\": {\"relations\": [{}, {}, {}], \"thresholds\": [2, 1]}}"),
            "map.json: elasticity.thresholds: three relations need two ascending thresholds [t1, t2]");
  EXPECT_EQ(json_error_of("{\n\"gap\": 1,\n\"steps\": }").rfind("map.json:3: not valid JSON", 0), 0u);
}

}  // namespace
}  // namespace vakhum
