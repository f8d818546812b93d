#pragma once
// The files of a command that writes one output per input bone into a
// folder (`skeleton assemble`, `skeleton register`): each named as its
// input, so that the folder reads as the database's own files.

#include <filesystem>
#include <vector>

#include "vakhum/io/atomic_output.h"

namespace vakhum {

/// Adds `folder`/NAME to `outputs` for each input NAME (a surface format's
/// extension unless `any_extension`; the folder made at commit) and returns
/// where each is to be written until commit, in the order of `inputs`.
/// InputError before anything is written when two inputs have the same
/// name (their outputs would overwrite each other); OutputPathError as
/// OutputSet::add.
std::vector<std::filesystem::path> add_bone_outputs(OutputSet& outputs, const std::filesystem::path& folder,
                                                    const std::vector<std::filesystem::path>& inputs,
                                                    bool any_extension = false);

}  // namespace vakhum
