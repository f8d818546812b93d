#pragma once
// The example trial bundled with vakhum (data/example/vakhum_example-walking.pgd,
// compiled into the library): a synthetic walking trial of the 7 segments
// that carries the guide's §6.2-6.3 right-thigh example verbatim (URPRTH,
// and DOFRTH frames 1, 2, 173 and 174). tools/make_example_trial.py made it.

#include <string_view>

#include "vakhum/kinematics/trial.h"

namespace vakhum {

/// The PGD text of the example trial.
std::string_view example_trial_text();

/// The parsed example trial.
Trial example_trial();

/// File name the example is known by: "vakhum_example-walking.pgd".
inline constexpr std::string_view example_trial_name = "vakhum_example-walking.pgd";

}  // namespace vakhum
