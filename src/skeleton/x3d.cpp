// X3D 3.3 XML encoding (ISO/IEC 19776-1) of the H-Anim humanoid
// (ISO/IEC 19774:2006 through the X3D H-Anim component, level 1).
#include "vakhum/skeleton/x3d.h"
#include "vakhum/io/xml_text.h"

#include "scene_text.h"
#include "vakhum/io/atomic_output.h"

namespace vakhum {
namespace {

using scene_text::append_number;
using scene_text::append_numbers;

// The X3D file, one scene_walk.h callback at a time. A joint of depth d is
// indented 2 + d levels, its segment one more, the segment's shapes and
// sites one more again.
class X3dEmitter final : public scene_text::TextEmitter {
 public:
  X3dEmitter(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : TextEmitter(animation, style, scene) {}

  void begin_scene() override {
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out_ += "<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" \"http://www.web3d.org/specifications/x3d-3.3.dtd\">\n";
    out_ += "<X3D profile=\"Immersive\" version=\"3.3\">\n<head>\n  <component name=\"H-Anim\" level=\"1\"/>\n";
    out_ += "  <meta name=\"title\" content=\"" + xml_escaped(a_.name) + "\"/>\n";
    out_ += "  <meta name=\"generator\" content=\"vakhum animate (guide chapter VI); metres; y up, x anterior, z right\"/>\n";
    out_ += "</head>\n<Scene>\n";
    out_ += "  <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n";
    // Bound first: the whole motion seen from the right side (side_view).
    out_ += "  <Viewpoint description=\"right side, the whole motion\" position=\"";
    append_numbers(out_, scene_text::side_viewpoint(a_));
    out_ += "\" orientation=\"0 0 1 0\" fieldOfView=\"";
    append_number(out_, side_view(a_).field_of_view);
    out_ += "\"/>\n";
    if (scene_.ground) append_ground();
    out_ += "  <HAnimHumanoid DEF=\"hanim_humanoid\" name=\"" + xml_escaped(a_.name) +
            "\" version=\"2.0\" info='\"humanoidVersion=2.0\" \"authorName=vakhum\"'>\n";
  }

  void begin_joint(std::size_t j, std::size_t depth, const std::optional<RigidTransform>& rest) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::string def = "hanim_" + joint.name;
    joint_defs_.push_back(def);
    indent(joint_indent(depth));
    out_ += "<HAnimJoint DEF=\"" + def + "\" name=\"" + joint.name + "\" containerField=\"" +
            (depth == 0 ? "skeleton" : "children") + "\" center=\"";
    append_numbers(out_, Eigen::Vector3d(joint.center * metres_per_mm));
    out_ += '"';
    if (rest) {
      const TransformFields first = transform_fields(*rest, joint.center);
      out_ += " rotation=\"";
      append_numbers(out_, first.rotation);
      out_ += "\" translation=\"";
      append_numbers(out_, first.translation);
      out_ += '"';
    }
    out_ += ">\n";
  }

  void begin_segment(std::size_t j, std::size_t depth) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::string def = "hanim_" + joint.segment_name;
    segment_defs_.push_back(def);
    indent(joint_indent(depth) + 1);
    out_ += "<HAnimSegment DEF=\"" + def + "\" name=\"" + joint.segment_name + "\">\n";
  }

  void shape(std::size_t j, const AnimationShape& shape, std::size_t depth) override {
    const std::size_t at = joint_indent(depth) + 2;
    indent(at);
    out_ += "<Shape>\n";
    indent(at + 1);
    out_ += "<Appearance><Material diffuseColor=\"";
    append_numbers(out_, scene_text::shape_colour(a_.joints[j], bones_), 3);
    out_ += "\"/></Appearance>\n";
    indent(at + 1);
    out_ += bones_ ? "<IndexedFaceSet solid=\"true\" ccw=\"true\" creaseAngle=\"1\" coordIndex=\""
                   : "<IndexedFaceSet solid=\"true\" ccw=\"true\" creaseAngle=\"0\" coordIndex=\"";
    for (std::size_t t = 0; t < shape.mesh.triangles.size(); ++t) {
      const auto& c = shape.mesh.triangles[t];
      if (t > 0) out_ += ' ';
      out_ += std::to_string(c[0]) + ' ' + std::to_string(c[1]) + ' ' + std::to_string(c[2]) + " -1";
    }
    out_ += "\">\n";
    indent(at + 2);
    out_ += "<Coordinate point=\"";
    for (std::size_t v = 0; v < shape.mesh.vertices.size(); ++v) {
      if (v > 0) out_ += ", ";
      append_numbers(out_, Eigen::Vector3d(shape.mesh.vertices[v] * metres_per_mm), 7);
    }
    out_ += "\"/>\n";
    indent(at + 1);
    out_ += "</IndexedFaceSet>\n";
    indent(at);
    out_ += "</Shape>\n";
  }

  void site(std::size_t j, std::size_t i, std::size_t depth) override {
    const AnimationJoint& joint = a_.joints[j];
    const std::string site = joint.sites.names[i] + "_pt";
    site_defs_.push_back("hanim_" + site);
    indent(joint_indent(depth) + 2);
    out_ += "<HAnimSite DEF=\"hanim_" + site + "\" name=\"" + site + "\" translation=\"";
    append_numbers(out_, Eigen::Vector3d(joint.sites.points.col(static_cast<Eigen::Index>(i)) * metres_per_mm));
    out_ += "\"/>\n";
  }

  void end_segment(std::size_t, std::size_t depth) override {
    indent(joint_indent(depth) + 1);
    out_ += "</HAnimSegment>\n";
  }

  void end_joint(std::size_t, std::size_t depth) override {
    indent(joint_indent(depth));
    out_ += "</HAnimJoint>\n";
  }

  void end_skeleton() override {
    for (const std::string& def : joint_defs_) out_ += "    <HAnimJoint USE=\"" + def + "\" containerField=\"joints\"/>\n";
    for (const std::string& def : segment_defs_) {
      out_ += "    <HAnimSegment USE=\"" + def + "\" containerField=\"segments\"/>\n";
    }
    for (const std::string& def : site_defs_) out_ += "    <HAnimSite USE=\"" + def + "\" containerField=\"sites\"/>\n";
    out_ += "  </HAnimHumanoid>\n";
    out_ += "  <TimeSensor DEF=\"hanim_clock\" cycleInterval=\"";
    append_number(out_, a_.duration(), 9);
    out_ += "\" loop=\"true\"/>\n";
    for (std::size_t n = 0; n < a_.frames; ++n) {
      if (n > 0) keys_ += ' ';
      append_number(keys_, scene_text::key_fraction(a_, n));
    }
  }

  void motion(std::size_t j, const std::vector<RigidTransform>& local) override {
    const AnimationJoint& joint = a_.joints[j];
    std::string rotations;
    std::string translations;
    for (std::size_t n = 0; n < local.size(); ++n) {
      const TransformFields f = transform_fields(local[n], joint.center);
      if (n > 0) {
        rotations += ", ";
        translations += ", ";
      }
      append_numbers(rotations, f.rotation);
      append_numbers(translations, f.translation);
    }
    const std::string rotation = joint.name + "_rotation";
    const std::string translation = joint.name + "_translation";
    out_ += "  <OrientationInterpolator DEF=\"" + rotation + "\" key=\"" + keys_ + "\" keyValue=\"" + rotations + "\"/>\n";
    out_ += "  <PositionInterpolator DEF=\"" + translation + "\" key=\"" + keys_ + "\" keyValue=\"" + translations +
            "\"/>\n";
    for (const auto& [interpolator, field] : {std::pair{rotation, "rotation"}, std::pair{translation, "translation"}}) {
      routes_ += "  <ROUTE fromNode=\"hanim_clock\" fromField=\"fraction_changed\" toNode=\"" + interpolator +
                 "\" toField=\"set_fraction\"/>\n";
      routes_ += "  <ROUTE fromNode=\"" + interpolator + "\" fromField=\"value_changed\" toNode=\"hanim_" + joint.name +
                 "\" toField=\"set_" + field + "\"/>\n";
    }
  }

  void end_scene() override {
    out_ += routes_;
    out_ += "</Scene>\n</X3D>\n";
  }

 private:
  static std::size_t joint_indent(std::size_t depth) { return 2 + depth; }
  void indent(std::size_t depth) { out_.append(2 * depth, ' '); }

  // ground_corners, drawn from both sides.
  void append_ground() {
    out_ += "  <Shape DEF=\"vakhum_ground\">\n    <Appearance><Material diffuseColor=\"";
    append_numbers(out_, scene_text::ground_colour(), 3);
    out_ += "\" emissiveColor=\"";
    append_numbers(out_, scene_text::ground_emissive_colour(), 3);
    out_ += "\"/></Appearance>\n    <IndexedFaceSet solid=\"false\" coordIndex=\"0 1 2 3 -1\">\n      <Coordinate point=\"";
    append_ground_points();
    out_ += "\"/>\n    </IndexedFaceSet>\n  </Shape>\n";
  }
};

}  // namespace

std::string x3d_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  return scene_text::emitted_text<X3dEmitter>(animation, style, scene);
}

void write_x3d(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
               const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, x3d_text(animation, style, scene));
}

}  // namespace vakhum
