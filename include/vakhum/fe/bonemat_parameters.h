#pragma once
// BONEMAT's parameters from a file (guide chapter IV §2), in two formats:
//
// 1. py_bonemat_abaqus's parameter file (Pegg & Gill 2016): `key = value`
//    lines, `#` starting a comment. Keys (case as written):
//      integration        None | HU | E            -> v1 | v2 | v3
//      gapValue           MPa                      -> gap
//      groupingDensity    mean | max               -> grouping (see below)
//      intSteps           integer >= 1             -> steps
//      rhoQCTa, rhoQCTb   rho_QCT = a + b HU       -> calibration
//      calibrationCorrect True | False             -> ash correction on/off
//      numCTparam         single | triple          -> correction intervals
//      rhoThresh1/2       rho_QCT thresholds
//      rhoAsha1..3, rhoAshb1..3  rho_ash = a + b rho_QCT per interval
//      numEparam          single | triple          -> elasticity intervals
//      Ethresh1/2         rho thresholds
//      Ea1..3, Eb1..3, Ec1..3    E = a + b rho^c per interval
//      minVal             MPa, the least E of a material -> min_modulus
//      poisson            nu
//      ignore             part names, ';'-separated (kept in
//                         `ignored_parts`; FeMesh has no parts)
//    A key left out keeps its default (fe/bonemat.h, fe/bone_density.h),
//    except that `triple` needs its thresholds and all three sets, and
//    calibrationCorrect = True needs numCTparam. py_bonemat's
//    groupingDensity picks the group's E (leader or mean); here, as in
//    BONEMAT, E is always the leader's and groupingDensity picks the
//    material's density.
//
// 2. Our JSON (a file ending in .json), every member optional:
//      { "method": "v1" | "v2" | "v3", "steps": 4, "gap": 1.0,
//        "grouping": "mean" | "max", "max_materials": 0, "poisson": 0.3,
//        "min_modulus": 1e-6,
//        "calibration": { "a": -0.021075, "b": 0.000786 },
//        "ash_correction": { "thresholds": [t1, t2],
//                            "relations": [ { "a": 0, "b": 1 }, ... ] },
//        "elasticity": { "thresholds": [t1, t2],
//                        "relations": [ { "a": 0, "b": 2017.3, "c": 2.46 } ] } }
//    with one relation (no thresholds) or three (two thresholds);
//    "ash_correction" present turns the correction on.
//
// Errors are ParseError(file, line, what): a line without '=', an unknown or
// repeated key, a value that is not a number or not one of the words
// allowed. (JSON errors carry the line of a syntax error, else line 0 and
// the member's path.)

#include <filesystem>
#include <string>
#include <vector>

#include "vakhum/fe/bonemat.h"

namespace vakhum {

struct BonematParameterFile {
  BonematOptions options;
  std::vector<std::string> ignored_parts;  ///< py_bonemat's `ignore`
};

/// Parses py_bonemat_abaqus's parameter file `text`; `file` names it in errors.
BonematParameterFile parse_bonemat_parameters(const std::string& text, const std::string& file);

/// Parses our JSON configuration `text`; `file` names it in errors.
BonematOptions parse_bonemat_json(const std::string& text, const std::string& file);

/// Reads `path`: JSON when it ends in .json, else py_bonemat's format.
BonematParameterFile read_bonemat_parameters(const std::filesystem::path& path);

}  // namespace vakhum
