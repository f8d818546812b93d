#pragma once
// A bone model ready to move with a PGD trial (guide §6.4): its mesh taken
// from the CT frame into the kinematics reference posture by Eq. 9, and the
// PGD segment whose motion (Eq. 4-8) it follows.

#include <string>

#include "vakhum/surface/tri_mesh.h"

namespace vakhum {

struct PosedBone {
  std::string name;     ///< the bone's name, from its file ("femur_r")
  std::string segment;  ///< PGD segment code that moves it: IPE RTH RSH RFO LTH LSH LFO.
                        ///< A PGD trial has no patella segment: a patella follows its
                        ///< thigh (RTH/LTH), after its own Table 3 registration.
  TriMesh mesh;         ///< vertices in the kinematics reference posture, mm (Eq. 9 applied)
};

}  // namespace vakhum
