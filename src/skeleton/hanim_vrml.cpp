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

// The H-Anim VRML97 file, one scene_walk.h callback at a time. A joint of
// depth d is indented 2 + 2 d levels, its segment two more (inside
// `children [`), the segment's shapes and sites two more again.
class HanimVrmlEmitter final : public scene_text::TextEmitter {
 public:
  HanimVrmlEmitter(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : TextEmitter(animation, style, scene) {}

  void begin_scene() override {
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
  }

  void begin_joint(std::size_t j, std::size_t depth, const std::optional<RigidTransform>& rest) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::size_t indent = joint_indent(depth);
    const std::string def = "hanim_" + joint.name;
    joint_defs_.push_back(def);
    line(indent, "DEF " + def + " Joint {");
    line(indent + 1, "name " + vrml_string(joint.name));
    field(indent + 1, "center", Eigen::Vector3d(joint.center * metres_per_mm));
    if (rest) {
      const TransformFields first = transform_fields(*rest, joint.center);
      field(indent + 1, "rotation", first.rotation);
      field(indent + 1, "translation", first.translation);
    }
    line(indent + 1, "children [");
  }

  void begin_segment(std::size_t j, std::size_t depth) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::size_t indent = joint_indent(depth) + 2;
    const std::string def = "hanim_" + joint.segment_name;
    segment_defs_.push_back(def);
    line(indent, "DEF " + def + " Segment {");
    line(indent + 1, "name " + vrml_string(joint.segment_name));
    line(indent + 1, "children [");
  }

  void shape(std::size_t j, const AnimationShape& shape, std::size_t depth) override {
    append_shape(out_, shape, scene_text::shape_colour(a_.joints[j], bones_), bones_, joint_indent(depth) + 4);
  }

  void site(std::size_t j, std::size_t i, std::size_t depth) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::string site = joint.sites.names[i] + "_pt";
    site_defs_.push_back("hanim_" + site);
    append_indent(out_, joint_indent(depth) + 4);
    out_ += "DEF hanim_" + site + " Site { name " + vrml_string(site) + " translation ";
    append_numbers(out_, Eigen::Vector3d(joint.sites.points.col(static_cast<Eigen::Index>(i)) * metres_per_mm));
    out_ += " }\n";
  }

  void end_segment(std::size_t, std::size_t depth) override { close_children(joint_indent(depth) + 2); }

  void end_joint(std::size_t, std::size_t depth) override { close_children(joint_indent(depth)); }

  void end_skeleton() override {
    out_ += "  ]\n";
    append_uses("joints", joint_defs_);
    append_uses("segments", segment_defs_);
    append_uses("sites", site_defs_);
    out_ += "}\n\n";
    out_ += "DEF hanim_clock TimeSensor { cycleInterval ";
    append_number(out_, a_.duration(), 9);
    out_ += " loop TRUE }\n";
    keys_ = "  key [";
    for (std::size_t n = 0; n < a_.frames; ++n) {
      keys_ += (n % 10 == 0) ? "\n    " : " ";
      append_number(keys_, scene_text::key_fraction(a_, n));
    }
    keys_ += "\n  ]\n";
  }

  void motion(std::size_t j, const std::vector<RigidTransform>& local) override {
    const AnimationJoint& joint = a_.joints[j];
    std::vector<TransformFields> fields;
    fields.reserve(local.size());
    for (const RigidTransform& motion : local) fields.push_back(transform_fields(motion, joint.center));
    for (const bool rotation : {true, false}) {
      const std::string def = joint.name + (rotation ? "_rotation" : "_translation");
      out_ += "DEF " + def + (rotation ? " OrientationInterpolator {\n" : " PositionInterpolator {\n");
      out_ += keys_;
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
      routes_ += "ROUTE hanim_clock.fraction_changed TO " + def + ".set_fraction\n";
      routes_ += "ROUTE " + def + ".value_changed TO hanim_" + joint.name +
                 (rotation ? ".set_rotation\n" : ".set_translation\n");
    }
  }

  void end_scene() override { out_ += routes_; }

 private:
  static std::size_t joint_indent(std::size_t depth) { return 2 + 2 * depth; }

  void line(std::size_t indent, const std::string& text) {
    append_indent(out_, indent);
    out_ += text;
    out_ += '\n';
  }

  // A field of numbers on its own line.
  template <class Vector>
  void field(std::size_t indent, const char* name, const Vector& values) {
    append_indent(out_, indent);
    out_ += name;
    out_ += ' ';
    append_numbers(out_, values);
    out_ += '\n';
  }

  // The `children [ ... ]` of a Joint or Segment at `indent`, and the node.
  void close_children(std::size_t indent) {
    line(indent + 1, "]");
    line(indent, "}");
  }

  void append_uses(const char* field, const std::vector<std::string>& defs) {
    out_ += std::string("  ") + field + " [";
    for (const std::string& def : defs) out_ += " USE " + def;
    out_ += " ]\n";
  }

  // ground_corners, drawn from both sides.
  void append_ground() {
    out_ += "DEF vakhum_ground Shape {\n  appearance Appearance { material Material { diffuseColor ";
    append_numbers(out_, scene_text::ground_colour(), 3);
    out_ += " emissiveColor ";
    append_numbers(out_, scene_text::ground_emissive_colour(), 3);
    out_ += " } }\n  geometry IndexedFaceSet {\n    solid FALSE\n    coord Coordinate { point [ ";
    append_ground_points();
    out_ += " ] }\n    coordIndex [ 0 1 2 3 -1 ]\n  }\n}\n\n";
  }
};

}  // namespace

std::string hanim_vrml_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  return scene_text::emitted_text<HanimVrmlEmitter>(animation, style, scene);
}

void write_hanim_vrml(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
                      const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, hanim_vrml_text(animation, style, scene));
}

}  // namespace vakhum
