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

class Writer {
 public:
  Writer(const Animation& animation, AnimationStyle style, const SceneOptions& scene)
      : a_(animation), bones_(style == AnimationStyle::bones), scene_(scene) {}

  std::string text() {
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
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      if (a_.joints[j].parent == AnimationJoint::no_parent) append_joint(j, 2, "skeleton");
    }
    for (const std::string& def : joint_defs_) out_ += "    <HAnimJoint USE=\"" + def + "\" containerField=\"joints\"/>\n";
    for (const std::string& def : segment_defs_) {
      out_ += "    <HAnimSegment USE=\"" + def + "\" containerField=\"segments\"/>\n";
    }
    for (const std::string& def : site_defs_) out_ += "    <HAnimSite USE=\"" + def + "\" containerField=\"sites\"/>\n";
    out_ += "  </HAnimHumanoid>\n";
    append_animation();
    out_ += "</Scene>\n</X3D>\n";
    return std::move(out_);
  }

 private:
  void indent(std::size_t depth) { out_.append(2 * depth, ' '); }

  void append_joint(std::size_t j, std::size_t depth, const char* container) {
    const AnimationJoint& joint = a_.joints[j];
    const std::string def = "hanim_" + joint.name;
    joint_defs_.push_back(def);
    indent(depth);
    out_ += "<HAnimJoint DEF=\"" + def + "\" name=\"" + joint.name + "\" containerField=\"" + container + "\" center=\"";
    append_numbers(out_, Eigen::Vector3d(joint.center * metres_per_mm));
    out_ += '"';
    if (joint_moves(a_, j)) {
      const TransformFields first = transform_fields(joint_local_motion(a_, j, 0), joint.center);
      out_ += " rotation=\"";
      append_numbers(out_, first.rotation);
      out_ += "\" translation=\"";
      append_numbers(out_, first.translation);
      out_ += '"';
    }
    out_ += ">\n";
    if (!joint.segment_name.empty()) append_segment(joint, depth + 1);
    for (std::size_t child = j + 1; child < a_.joints.size(); ++child) {
      if (a_.joints[child].parent == j) append_joint(child, depth + 1, "children");
    }
    indent(depth);
    out_ += "</HAnimJoint>\n";
  }

  void append_segment(const AnimationJoint& joint, std::size_t depth) {
    const std::string def = "hanim_" + joint.segment_name;
    segment_defs_.push_back(def);
    indent(depth);
    out_ += "<HAnimSegment DEF=\"" + def + "\" name=\"" + joint.segment_name + "\">\n";
    for (const AnimationShape& shape : joint.shapes) append_shape(joint, shape, depth + 1);
    for (std::size_t i = 0; i < joint.sites.names.size(); ++i) {
      const std::string site = joint.sites.names[i] + "_pt";
      site_defs_.push_back("hanim_" + site);
      indent(depth + 1);
      out_ += "<HAnimSite DEF=\"hanim_" + site + "\" name=\"" + site + "\" translation=\"";
      append_numbers(out_, Eigen::Vector3d(joint.sites.points.col(static_cast<Eigen::Index>(i)) * metres_per_mm));
      out_ += "\"/>\n";
    }
    indent(depth);
    out_ += "</HAnimSegment>\n";
  }

  void append_shape(const AnimationJoint& joint, const AnimationShape& shape, std::size_t depth) {
    indent(depth);
    out_ += "<Shape>\n";
    indent(depth + 1);
    out_ += "<Appearance><Material diffuseColor=\"";
    append_numbers(out_, scene_text::shape_colour(joint, bones_), 3);
    out_ += "\"/></Appearance>\n";
    indent(depth + 1);
    out_ += bones_ ? "<IndexedFaceSet solid=\"true\" ccw=\"true\" creaseAngle=\"1\" coordIndex=\""
                   : "<IndexedFaceSet solid=\"true\" ccw=\"true\" creaseAngle=\"0\" coordIndex=\"";
    for (std::size_t t = 0; t < shape.mesh.triangles.size(); ++t) {
      const auto& c = shape.mesh.triangles[t];
      if (t > 0) out_ += ' ';
      out_ += std::to_string(c[0]) + ' ' + std::to_string(c[1]) + ' ' + std::to_string(c[2]) + " -1";
    }
    out_ += "\">\n";
    indent(depth + 2);
    out_ += "<Coordinate point=\"";
    for (std::size_t v = 0; v < shape.mesh.vertices.size(); ++v) {
      if (v > 0) out_ += ", ";
      append_numbers(out_, Eigen::Vector3d(shape.mesh.vertices[v] * metres_per_mm), 7);
    }
    out_ += "\"/>\n";
    indent(depth + 1);
    out_ += "</IndexedFaceSet>\n";
    indent(depth);
    out_ += "</Shape>\n";
  }

  void append_animation() {
    out_ += "  <TimeSensor DEF=\"hanim_clock\" cycleInterval=\"";
    append_number(out_, a_.duration(), 9);
    out_ += "\" loop=\"true\"/>\n";
    std::string keys;
    for (std::size_t n = 0; n < a_.frames; ++n) {
      if (n > 0) keys += ' ';
      append_number(keys, a_.frames > 1 ? static_cast<double>(n) / static_cast<double>(a_.frames - 1) : 0.0);
    }
    std::string routes;
    for (std::size_t j = 0; j < a_.joints.size(); ++j) {
      if (!joint_moves(a_, j)) continue;
      const AnimationJoint& joint = a_.joints[j];
      std::string rotations;
      std::string translations;
      for (std::size_t n = 0; n < a_.frames; ++n) {
        const TransformFields f = transform_fields(joint_local_motion(a_, j, n), joint.center);
        if (n > 0) {
          rotations += ", ";
          translations += ", ";
        }
        append_numbers(rotations, f.rotation);
        append_numbers(translations, f.translation);
      }
      const std::string rotation = joint.name + "_rotation";
      const std::string translation = joint.name + "_translation";
      out_ += "  <OrientationInterpolator DEF=\"" + rotation + "\" key=\"" + keys + "\" keyValue=\"" + rotations + "\"/>\n";
      out_ += "  <PositionInterpolator DEF=\"" + translation + "\" key=\"" + keys + "\" keyValue=\"" + translations +
              "\"/>\n";
      for (const auto& [interpolator, field] : {std::pair{rotation, "rotation"}, std::pair{translation, "translation"}}) {
        routes += "  <ROUTE fromNode=\"hanim_clock\" fromField=\"fraction_changed\" toNode=\"" + interpolator +
                  "\" toField=\"set_fraction\"/>\n";
        routes += "  <ROUTE fromNode=\"" + interpolator + "\" fromField=\"value_changed\" toNode=\"hanim_" + joint.name +
                  "\" toField=\"set_" + field + "\"/>\n";
      }
    }
    out_ += routes;
  }

  // ground_corners, drawn from both sides.
  void append_ground() {
    out_ += "  <Shape DEF=\"vakhum_ground\">\n    <Appearance><Material diffuseColor=\"";
    append_numbers(out_, scene_text::ground_colour(), 3);
    out_ += "\" emissiveColor=\"";  // lit by itself: a side view sees it at a grazing angle
    append_numbers(out_, Eigen::Vector3d(0.6 * scene_text::ground_colour()), 3);
    out_ += "\"/></Appearance>\n    <IndexedFaceSet solid=\"false\" coordIndex=\"0 1 2 3 -1\">\n      <Coordinate point=\"";
    const auto corners = ground_corners(a_);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (i > 0) out_ += ", ";
      append_numbers(out_, Eigen::Vector3d(corners[i] * metres_per_mm));
    }
    out_ += "\"/>\n    </IndexedFaceSet>\n  </Shape>\n";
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

std::string x3d_text(const Animation& animation, AnimationStyle style, const SceneOptions& scene) {
  return Writer(animation, style, scene).text();
}

void write_x3d(const Animation& animation, AnimationStyle style, const std::filesystem::path& path,
               const SceneOptions& scene) {
  check_animation_meshes(animation, path);
  write_file_atomically(path, x3d_text(animation, style, scene));
}

}  // namespace vakhum
