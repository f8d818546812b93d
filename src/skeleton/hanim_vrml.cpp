// H-Anim 1.1 humanoid in VRML97 (Humanoid Animation Working Group,
// "Specification for a Standard Humanoid, version 1.1", 1999; ISO/IEC
// 14772-1:1997 for the VRML97 nodes). The PROTO interfaces below follow
// the 1.1 specification's declarations.
#include "vakhum/skeleton/hanim_vrml.h"

#include "scene_text.h"
#include "vakhum/io/atomic_output.h"

namespace vakhum {
namespace {

using scene_text::append_number;
using scene_text::append_numbers;

constexpr std::string_view hanim_protos = R"(PROTO Humanoid [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f center 0 0 0
  exposedField MFNode humanoidBody [ ]
  exposedField MFString info [ ]
  exposedField MFNode joints [ ]
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFNode segments [ ]
  exposedField MFNode sites [ ]
  exposedField SFVec3f translation 0 0 0
  exposedField SFString version "1.1"
  exposedField MFNode viewpoints [ ]
] {
  Transform {
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    center IS center
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
    children [
      Group { children IS viewpoints }
      Group { children IS humanoidBody }
    ]
  }
}
PROTO Joint [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children [ ]
  exposedField MFFloat llimit [ ]
  exposedField SFRotation limitOrientation 0 0 1 0
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFFloat stiffness [ 0 0 0 ]
  exposedField SFVec3f translation 0 0 0
  exposedField MFFloat ulimit [ ]
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Transform {
    children IS children
    translation IS translation
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    center IS center
    addChildren IS addChildren
    removeChildren IS removeChildren
  }
}
PROTO Segment [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f centerOfMass 0 0 0
  exposedField MFNode children [ ]
  exposedField SFNode coord NULL
  exposedField MFNode displacers [ ]
  exposedField SFFloat mass 0
  exposedField MFFloat momentsOfInertia [ 0 0 0 0 0 0 0 0 0 ]
  exposedField SFString name ""
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Group {
    addChildren IS addChildren
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    children IS children
    removeChildren IS removeChildren
  }
}
PROTO Site [
  exposedField MFNode children [ ]
  exposedField SFString name ""
  exposedField SFVec3f center 0 0 0
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField SFVec3f translation 0 0 0
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Transform {
    children IS children
    center IS center
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    addChildren IS addChildren
    removeChildren IS removeChildren
  }
}
)";

// A VRML string literal (§5.9): quotes and backslashes escaped.
std::string vrml_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

void append_indent(std::string& out, std::size_t depth) { out.append(2 * depth, ' '); }

void append_shape(std::string& out, const AnimationShape& shape, const Eigen::Vector3d& colour, bool bones,
                  std::size_t depth) {
  append_indent(out, depth);
  out += "Shape {  # " + shape.name + "\n";
  append_indent(out, depth + 1);
  out += "appearance Appearance { material Material { diffuseColor ";
  append_numbers(out, colour, 3);
  out += " } }\n";
  append_indent(out, depth + 1);
  out += bones ? "geometry IndexedFaceSet { solid TRUE ccw TRUE creaseAngle 1\n"
               : "geometry IndexedFaceSet { solid TRUE ccw TRUE creaseAngle 0\n";
  append_indent(out, depth + 2);
  out += "coord Coordinate { point [\n";
  for (const Eigen::Vector3d& p : shape.mesh.vertices) {
    append_indent(out, depth + 3);
    append_numbers(out, Eigen::Vector3d(p * metres_per_mm), 7);
    out += ",\n";
  }
  append_indent(out, depth + 2);
  out += "] }\n";
  append_indent(out, depth + 2);
  out += "coordIndex [\n";
  for (const auto& t : shape.mesh.triangles) {
    append_indent(out, depth + 3);
    out += std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + " -1,\n";
  }
  append_indent(out, depth + 2);
  out += "]\n";
  append_indent(out, depth + 1);
  out += "}\n";
  append_indent(out, depth);
  out += "}\n";
}

class Writer {
 public:
  Writer(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), bones_(style == AnimationStyle::bones), scene_(scene) {}

  std::string text() {
    out_ += "#VRML V2.0 utf8\n";
    out_ += "# H-Anim 1.1 humanoid: " + a_.name + ", " + std::to_string(a_.frames) + " frames, written by vakhum.\n";
    out_ += "# Units: metres. Frame: y up, x anterior, z right (guide §6.2).\n\n";
    out_ += hanim_protos;
    out_ += "\nWorldInfo { title " + vrml_string(a_.name) + " info [ \"vakhum animate: PGD kinematics (guide chapter VI)\" ] }\n";
    out_ += "NavigationInfo { type [ \"EXAMINE\" \"ANY\" ] headlight TRUE }\n";
    // Bound first: the whole motion seen from the right side (side_view).
    out_ += "Viewpoint { description \"right side, the whole motion\" position ";
    append_numbers(out_, scene_text::side_viewpoint(a_));
    out_ += " orientation 0 0 1 0 fieldOfView ";
    append_number(out_, side_view(a_).field_of_view);
    out_ += " }\n\n";
    if (scene_.ground) append_ground();
    out_ += "DEF hanim_humanoid Humanoid {\n  name " + vrml_string(a_.name) + "\n  version \"1.1\"\n";
    out_ += "  info [ \"humanoidVersion=1.1\" \"authorName=vakhum\" ]\n  humanoidBody [\n";
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      if (a_.joints[j].parent == AnimationJoint::no_parent) append_joint(j, 2);
    }
    out_ += "  ]\n";
    append_uses("joints", joint_defs_);
    append_uses("segments", segment_defs_);
    append_uses("sites", site_defs_);
    out_ += "}\n\n";
    append_animation();
    return std::move(out_);
  }

 private:
  void append_uses(const char* field, const std::vector<std::string>& defs) {
    out_ += std::string("  ") + field + " [";
    for (const std::string& def : defs) out_ += " USE " + def;
    out_ += " ]\n";
  }

  void append_joint(std::size_t j, std::size_t depth) {
    const AnimationJoint& joint = a_.joints[j];
    const TransformFields first = transform_fields(joint_local_motion(a_, j, 0), joint.center);
    const std::string def = "hanim_" + joint.name;
    joint_defs_.push_back(def);
    append_indent(out_, depth);
    out_ += "DEF " + def + " Joint {\n";
    append_indent(out_, depth + 1);
    out_ += "name " + vrml_string(joint.name) + "\n";
    append_indent(out_, depth + 1);
    out_ += "center ";
    append_numbers(out_, Eigen::Vector3d(joint.center * metres_per_mm));
    out_ += '\n';
    if (joint_moves(a_, j)) {
      append_indent(out_, depth + 1);
      out_ += "rotation ";
      append_numbers(out_, first.rotation);
      out_ += "\n";
      append_indent(out_, depth + 1);
      out_ += "translation ";
      append_numbers(out_, first.translation);
      out_ += "\n";
    }
    append_indent(out_, depth + 1);
    out_ += "children [\n";
    if (!joint.segment_name.empty()) append_segment(joint, depth + 2);
    for (std::size_t child = j + 1; child < a_.joints.size(); ++child) {
      if (a_.joints[child].parent == j) append_joint(child, depth + 2);
    }
    append_indent(out_, depth + 1);
    out_ += "]\n";
    append_indent(out_, depth);
    out_ += "}\n";
  }

  void append_segment(const AnimationJoint& joint, std::size_t depth) {
    const std::string def = "hanim_" + joint.segment_name;
    segment_defs_.push_back(def);
    append_indent(out_, depth);
    out_ += "DEF " + def + " Segment {\n";
    append_indent(out_, depth + 1);
    out_ += "name " + vrml_string(joint.segment_name) + "\n";
    append_indent(out_, depth + 1);
    out_ += "children [\n";
    for (const AnimationShape& shape : joint.shapes) {
      append_shape(out_, shape, scene_text::shape_colour(joint, bones_), bones_, depth + 2);
    }
    for (std::size_t i = 0; i < joint.sites.names.size(); ++i) {
      const std::string site = joint.sites.names[i] + "_pt";
      site_defs_.push_back("hanim_" + site);
      append_indent(out_, depth + 2);
      out_ += "DEF hanim_" + site + " Site { name " + vrml_string(site) + " translation ";
      append_numbers(out_, Eigen::Vector3d(joint.sites.points.col(static_cast<Eigen::Index>(i)) * metres_per_mm));
      out_ += " }\n";
    }
    append_indent(out_, depth + 1);
    out_ += "]\n";
    append_indent(out_, depth);
    out_ += "}\n";
  }

  void append_keys() {
    out_ += "  key [";
    for (std::size_t n = 0; n < a_.frames; ++n) {
      out_ += (n % 10 == 0) ? "\n    " : " ";
      append_number(out_, a_.frames > 1 ? static_cast<double>(n) / static_cast<double>(a_.frames - 1) : 0.0);
    }
    out_ += "\n  ]\n";
  }

  void append_animation() {
    out_ += "DEF hanim_clock TimeSensor { cycleInterval ";
    append_number(out_, a_.duration(), 9);
    out_ += " loop TRUE }\n";
    std::string routes;
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      if (!joint_moves(a_, j)) continue;
      const AnimationJoint& joint = a_.joints[j];
      std::vector<TransformFields> fields;
      fields.reserve(a_.frames);
      for (std::size_t n = 0; n < a_.frames; ++n) fields.push_back(transform_fields(joint_local_motion(a_, j, n), joint.center));
      for (const bool rotation : {true, false}) {
        const std::string def = joint.name + (rotation ? "_rotation" : "_translation");
        out_ += "DEF " + def + (rotation ? " OrientationInterpolator {\n" : " PositionInterpolator {\n");
        append_keys();
        out_ += "  keyValue [\n";
        for (const TransformFields& f : fields) {
          out_ += "    ";
          if (rotation) {
            append_numbers(out_, f.rotation);
          } else {
            append_numbers(out_, f.translation);
          }
          out_ += ",\n";
        }
        out_ += "  ]\n}\n";
        routes += "ROUTE hanim_clock.fraction_changed TO " + def + ".set_fraction\n";
        routes += "ROUTE " + def + ".value_changed TO hanim_" + joint.name +
                  (rotation ? ".set_rotation\n" : ".set_translation\n");
      }
    }
    out_ += routes;
  }

  // ground_corners, drawn from both sides.
  void append_ground() {
    out_ += "DEF vakhum_ground Shape {\n  appearance Appearance { material Material { diffuseColor ";
    append_numbers(out_, scene_text::ground_colour(), 3);
    out_ += " emissiveColor ";  // lit by itself: a side view sees it at a grazing angle
    append_numbers(out_, Eigen::Vector3d(0.6 * scene_text::ground_colour()), 3);
    out_ += " } }\n  geometry IndexedFaceSet {\n    solid FALSE\n    coord Coordinate { point [ ";
    const auto corners = ground_corners(a_);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (i > 0) out_ += ", ";
      append_numbers(out_, Eigen::Vector3d(corners[i] * metres_per_mm));
    }
    out_ += " ] }\n    coordIndex [ 0 1 2 3 -1 ]\n  }\n}\n\n";
  }

  const Animation& a_;
  bool bones_;
  SceneOptions scene_;
  std::string out_;
  std::vector<std::string> joint_defs_;
  std::vector<std::string> segment_defs_;
  std::vector<std::string> site_defs_;
};

}  // namespace

std::string hanim_vrml_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  return Writer(animation, style, scene).text();
}

void write_hanim_vrml(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                      const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, hanim_vrml_text(animation, style, scene));
}

}  // namespace vakhum
