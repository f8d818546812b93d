// Chapter VI: PGD trials, poses (Eq. 4-8), landmark simulation (Eq. 1, 4),
// joint angles and smoothing. Frames: the guide numbers them from 1; every
// array here is indexed from 0, so that index n holds the guide's frame n + 1.
#include <map>
#include <string>
#include <vector>

#include "bindings.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/joint_angles.h"
#include "vakhum/kinematics/joint_angles_file.h"
#include "vakhum/kinematics/opensim_storage.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"
#include "vakhum/kinematics/simulation.h"
#include "vakhum/kinematics/smoothing.h"
#include "vakhum/kinematics/trc.h"

namespace vakhum::python {
namespace {

// (R, d) of a series of transforms, as views of one buffer moved into a
// capsule: R of shape (frames, 3, 3), d of shape (frames, 3). A
// RigidTransform is 12 doubles: R column-major, then d.
py::tuple pose_arrays(std::vector<RigidTransform>&& transforms) {
  static_assert(sizeof(RigidTransform) == 12 * sizeof(double));
  auto* heap = new std::vector<RigidTransform>(std::move(transforms));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<RigidTransform>*>(p); });
  const auto frames = static_cast<py::ssize_t>(heap->size());
  double* base = heap->empty() ? nullptr : heap->front().rotation.data();
  return py::make_tuple(view<double>(base, {frames, 3, 3}, {12, 1, 3}, owner),
                        view<double>(base == nullptr ? nullptr : base + 9, {frames, 3}, {12, 1}, owner));
}

SegmentLandmarks landmark_option(bool subset) { return subset ? SegmentLandmarks::subset : SegmentLandmarks::all; }

// A LandmarkSet as (names, points of shape (n, 3)).
py::tuple landmark_arrays(LandmarkSet&& set) {
  std::vector<std::string> names = std::move(set.names);
  const auto n = static_cast<py::ssize_t>(names.size());
  auto points = std::move(set.points);  // 3 x n, column-major: point k at 3k
  return py::make_tuple(names, owning_array<double>(std::move(points), {n, 3}, {3, 1}));
}

// Marker trajectories as a dict name -> (frames, 3) view of one buffer
// (marker m of M at frame f is column f M + m), moved into a capsule.
std::map<std::string, py::array_t<double>> marker_arrays(MarkerTrajectories&& trajectories) {
  auto* heap = new MarkerTrajectories(std::move(trajectories));
  py::capsule owner(heap, [](void* p) { delete static_cast<MarkerTrajectories*>(p); });
  const auto markers = static_cast<py::ssize_t>(heap->names.size());
  const auto frames = static_cast<py::ssize_t>(heap->frame_count());
  std::map<std::string, py::array_t<double>> result;
  for (py::ssize_t m = 0; m < markers; ++m) {
    result.emplace(heap->names[static_cast<std::size_t>(m)],
                   view<double>(heap->positions.data() + 3 * m, {frames, 3}, {3 * markers, 1}, owner));
  }
  return result;
}

// Eq. 1 then Eq. 4 for every landmark of every moving segment, at every frame.
MarkerTrajectories trajectories(const Trial& trial, bool subset, const LandmarkAssignment& assign) {
  py::gil_scoped_release release;
  return landmark_trajectories(landmark_simulation(trial, landmark_option(subset), assign));
}

Side parse_side(const std::string& text) {
  if (text == "right") return Side::right;
  if (text == "left") return Side::left;
  throw py::value_error("unknown side '" + text + "': expected 'right' or 'left'");
}

JointAngles compute_angles(const Trial& trial, const std::vector<std::string>& side_names, const std::string& hip_centre,
                           const LandmarkAssignment& assign) {
  std::vector<Side> sides;
  for (const auto& name : side_names) sides.push_back(parse_side(name));
  if (hip_centre != "femoral_head" && hip_centre != "acetabulum") {
    throw py::value_error("unknown hip_centre '" + hip_centre + "': expected 'femoral_head' or 'acetabulum'");
  }
  py::gil_scoped_release release;
  return joint_angles(trial, sides, assign, hip_centre == "acetabulum" ? HipCentre::acetabulum : HipCentre::femoral_head);
}

std::map<std::string, py::array_t<double>> angles(const Trial& trial, const std::vector<std::string>& side_names,
                                                   const std::string& hip_centre, const LandmarkAssignment& assign) {
  const JointAngles result = compute_angles(trial, side_names, hip_centre, assign);
  std::map<std::string, py::array_t<double>> out;
  for (const JointAngleSeries& series : result.series) {
    std::vector<double> values(3 * result.frames);
    for (std::size_t n = 0; n < result.frames; ++n) {
      values[3 * n] = series.flexion[n];
      values[3 * n + 1] = series.adduction[n];
      values[3 * n + 2] = series.rotation[n];
    }
    const std::string key = std::string(side_name(series.side)) + "_" + std::string(joint_name(series.joint));
    out.emplace(key, owning_array<double>(std::move(values), {static_cast<py::ssize_t>(result.frames), 3}, {3, 1}));
  }
  return out;
}

}  // namespace

void bind_kinematics(py::module_& m) {
  py::class_<Trial> trial(m, "Trial",
                          "A PGD trial (guide chapter VI): the CAL landmarks, URP reference postures and DOF poses of\n"
                          "its segments (IPE, RTH, RSH, RFO, LTH, LSH, LFO), every record kept so that it writes back.\n"
                          "Arrays are indexed from 0: index n is the guide's frame n + 1.");
  trial
      .def(py::init<>(), "An empty trial, to be filled with set_landmark, set_urp and set_dof and written by write_pgd.")
      .def(
          "set_landmark",
          [](Trial& t, std::string_view landmark, const py::array_t<double, py::array::c_style | py::array::forcecast>& position) {
            set_calibration_landmark(t, landmark, to_vector3(position, "set_landmark"));
          },
          py::arg("landmark"), py::arg("position"),
          "Guide chapter VI (the PGD file): "
          "Adds or replaces the CAL record of a landmark: position (3,) in its segment's technical frame, mm.")
      .def(
          "set_urp",
          [](Trial& t, std::string_view segment, const py::array_t<double, py::array::c_style | py::array::forcecast>& six) {
            if (six.size() != 6) throw py::value_error("set_urp: expected 6 numbers: rotation vector (deg), position (mm)");
            const double* v = six.data();
            set_reference_posture(t, segment, {v[0], v[1], v[2]}, {v[3], v[4], v[5]});
          },
          py::arg("segment"), py::arg("urp"),
          "Adds or replaces the URP record of a segment (guide §6.2): shape (6,), rotation vector in degrees and\n"
          "position in mm of the technical frame in the upright reference posture.")
      .def(
          "set_dof",
          [](Trial& t, std::string_view segment, const py::array_t<double, py::array::c_style | py::array::forcecast>& rows,
             double interval) {
            if (rows.ndim() != 2 || rows.shape(1) != 6) throw py::value_error("set_dof: expected rows of shape (frames, 6)");
            const DofRecord* existing = find_dof(t, segment);
            if (existing != nullptr && existing->frame_count() != static_cast<std::size_t>(rows.shape(0))) {
              throw py::value_error("set_dof: segment " + std::string(segment) + " has " +
                                    std::to_string(existing->frame_count()) +
                                    " frames; its frame count cannot change (arrays from dof() may view it): "
                                    "build a new Trial");
            }
            set_dof(t, segment, interval, std::vector<double>(rows.data(), rows.data() + rows.size()));
          },
          py::arg("segment"), py::arg("rows"), py::arg("interval"),
          "Adds or replaces the DOF record of a segment (guide §6.3): rows of shape (frames, 6), the rotation\n"
          "vector in degrees and the position in mm of the technical frame at each frame; interval in s.\n"
          "An existing record keeps its frame count (arrays from dof() stay valid).")
      .def_property_readonly("segments", &trial_segments,
                             "Segment codes with a URP or DOF record, in the order of Eq. 6, then others in file order.")
      .def_property_readonly(
          "landmarks",
          [](const Trial& t) {
            std::map<std::string, py::array_t<double>> out;
            for (const CalRecord* cal : calibration_landmarks(t)) out.emplace(cal->landmark, to_numpy(cal->position));
            return out;
          },
          "The CAL landmarks: code -> position (3,) in its segment's technical frame, mm.")
      .def("frame_count", [](const Trial& t, std::string_view segment) { return segment_dof(t, segment).frame_count(); },
           py::arg("segment"), "Guide chapter VI (the PGD file): "
                               "Frames of the segment's DOF record (InputError if it has none).")
      .def("interval", [](const Trial& t, std::string_view segment) { return segment_dof(t, segment).interval; },
           py::arg("segment"), "Guide chapter VI (the PGD file): "
                               "Seconds between frames of the segment's DOF record.")
      .def(
          "dof",
          [](py::object self, std::string_view segment) {
            auto& dof = const_cast<DofRecord&>(segment_dof(self.cast<const Trial&>(), segment));
            const auto frames = static_cast<py::ssize_t>(dof.frame_count());
            return view<double>(dof.rows.data(), {frames, 6}, {6, 1}, self);
          },
          py::arg("segment"),
          "The DOF rows (guide §6.3) of a segment: shape (frames, 6), the rotation vector in degrees and\n"
          "the position in mm of the technical frame in the global frame. A view of the trial's memory\n"
          "(no copy): writing to it changes the trial, and write_pgd writes the change.")
      .def(
          "urp",
          [](const Trial& t, std::string_view segment) {
            const UrpRecord* urp = find_urp(t, segment);
            if (urp == nullptr) throw InputError("segment " + std::string(segment) + " has no URP record");
            py::array_t<double> out(6);
            for (int i = 0; i < 3; ++i) {
              out.mutable_at(i) = urp->rotation_vector[i];
              out.mutable_at(i + 3) = urp->position[i];
            }
            return out;
          },
          py::arg("segment"),
          "The URP record (guide §6.2) of a segment: shape (6,), rotation vector in degrees and position\n"
          "in mm of the technical frame in the upright reference posture.")
      .def(
          "poses",
          [](const Trial& t, std::string_view segment) {
            std::vector<RigidTransform> motions;
            {
              py::gil_scoped_release release;
              motions = segment_motions(t, segment);
            }
            return pose_arrays(std::move(motions));
          },
          py::arg("segment"),
          "Eq. 5 (Eq. 7-8 for every segment, guide §6.3): (R, d), the motion from the reference posture\n"
          "to each frame, R_n = R_DOF,n R_URP^T and d_n = -R_n d_URP + d_DOF,n, so that a landmark of the\n"
          "reference posture moves to R[n] @ a + d[n] (Eq. 4). R: shape (frames, 3, 3); d: (frames, 3), mm.\n"
          "Both are views of one buffer computed for the call (no further copy).")
      .def(
          "technical_poses",
          [](const Trial& t, std::string_view segment) {
            std::vector<RigidTransform> poses;
            {
              py::gil_scoped_release release;
              const DofRecord& dof = segment_dof(t, segment);
              poses.reserve(dof.frame_count());
              for (std::size_t n = 0; n < dof.frame_count(); ++n) poses.push_back(technical_to_global(dof.rows.data() + 6 * n));
            }
            return pose_arrays(std::move(poses));
          },
          py::arg("segment"),
          "The DOF rows as transforms (guide §6.3): (R, d) of the technical frame in the global frame at\n"
          "each frame, R: (frames, 3, 3), d: (frames, 3) mm.")
      .def("reference_pose", [](const Trial& t, std::string_view segment) { return to_matrix4(reference_pose(t, segment)); },
           py::arg("segment"),
           "The URP as the 4 x 4 technical_to_global transform of the upright reference posture (Eq. 1), mm.")
      .def(
          "anatomical_segment",
          [](const Trial& t, std::string_view segment, bool subset, const LandmarkAssignment& assign) {
            return landmark_arrays(anatomical_segment(t, segment, landmark_option(subset), assign));
          },
          py::arg("segment"), py::arg("subset") = false, py::arg("assign") = LandmarkAssignment{},
          "§6.1: the segment's landmarks A_segment in its technical frame: (names, points (n, 3) mm).\n"
          "subset=True takes the four landmarks of the guide's second option (Figures 7 and 8);\n"
          "assign overrides the landmark -> segment rule, e.g. {'RAC': 'RTH'}.")
      .def(
          "reference_posture",
          [](const Trial& t, std::string_view segment, bool subset, const LandmarkAssignment& assign) {
            return landmark_arrays(reference_posture(t, segment, landmark_option(subset), assign));
          },
          py::arg("segment"), py::arg("subset") = false, py::arg("assign") = LandmarkAssignment{},
          "Eq. 1 (guide §6.2): A_segment,ref = R_URP A_segment + d_URP: (names, points (n, 3) mm) of the\n"
          "segment's landmarks in the upright reference posture.")
      .def(
          "simulate",
          [](const Trial& t, bool subset, const LandmarkAssignment& assign) {
            return marker_arrays(trajectories(t, subset, assign));
          },
          py::arg("subset") = false, py::arg("assign") = LandmarkAssignment{},
          "Eq. 1 then Eq. 4 (guide §6.2-6.3): every landmark of every segment that has URP and DOF records,\n"
          "at every frame: a dict landmark code -> positions of shape (frames, 3), mm, in the global frame\n"
          "(NaN after the last frame of a segment with fewer frames). The same numbers as `vakhum pgd\n"
          "simulate`; the arrays are views of one buffer.")
      .def("__repr__", [](const Trial& t) {
        std::string text = "<vakhum.Trial segments=[";
        for (const auto& s : trial_segments(t)) text += (text.back() == '[' ? "" : ", ") + s;
        return text + "]>";
      });

  m.def(
      "read_pgd",
      [](const std::filesystem::path& path) {
        py::gil_scoped_release release;
        return read_pgd(path);
      },
      py::arg("path"),
      "Reads a PGD trial (guide chapter VI; docs/pgd-format.md), plain or gzip-compressed, also from\n"
      "inside a .zip archive (DATA/vakhum_pgd_invivo/x.zip/member.pgd). ParseError with file:line.");
  m.def("parse_pgd", &parse_pgd, py::arg("text"), py::arg("source_name") = "<string>",
        py::call_guard<py::gil_scoped_release>(), "Guide chapter VI (the PGD file): "
                                                  "Parses PGD text; source_name names it in error messages.");
  m.def("format_pgd", &format_pgd, py::arg("trial"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter VI (the PGD file): "
        "The canonical PGD text of a trial (a canonical file reads and writes back byte for byte).");
  m.def("write_pgd", &write_pgd, py::arg("trial"), py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter VI (the PGD file): "
        "Writes a trial as PGD, atomically (a failure leaves nothing).");
  m.def("example_trial", &example_trial,
        "The example walking trial bundled with vakhum: 7 segments, carrying the guide's §6.2-6.3\n"
        "right-thigh example verbatim (URPRTH; DOFRTH frames 1, 2, 173 and 174).");
  m.def("joint_angles", &angles, py::arg("trial"), py::arg("sides") = std::vector<std::string>{"right", "left"},
        py::arg("hip_centre") = "femoral_head", py::arg("assign") = LandmarkAssignment{},
        "Hip, knee and ankle angles at every frame (docs/joint-angles.md: Grood & Suntay's JCS, z-x-y, on\n"
        "the §7.3 anatomical frames): a dict 'right_hip', 'right_knee', ..., 'left_ankle' -> shape\n"
        "(frames, 3), degrees: flexion (ankle: dorsiflexion) +, adduction +, internal rotation +.\n"
        "The same numbers as `vakhum pgd angles`.");
  m.def(
      "write_trc",
      [](const Trial& t, const std::filesystem::path& path, bool subset, const LandmarkAssignment& assign) {
        const MarkerTrajectories markers = trajectories(t, subset, assign);
        py::gil_scoped_release release;
        write_trc(path, markers);
      },
      py::arg("trial"), py::arg("path"), py::arg("subset") = false, py::arg("assign") = LandmarkAssignment{},
      "The simulated landmarks (Eq. 1, 4) as an OpenSim TRC marker file (docs/opensim.md): mm, rate 1 / the\n"
      "DOF interval, one X/Y/Z triple per landmark; the guide's global frame has OpenSim's axes. As\n"
      "`vakhum pgd export -o x.trc`. Atomic.");
  m.def(
      "read_trc",
      [](const std::filesystem::path& path) {
        MarkerTrajectories markers;
        {
          py::gil_scoped_release release;
          markers = read_trc(path);
        }
        py::dict result;
        result["rate"] = markers.rate;
        result["units"] = markers.units;
        result["time"] = py::array_t<double>(static_cast<py::ssize_t>(markers.time.size()), markers.time.data());
        result["markers"] = marker_arrays(std::move(markers));
        return result;
      },
      py::arg("path"),
      "Guide chapter VI (trials exchanged with OpenSim): "
      "Reads an OpenSim TRC marker file (docs/opensim.md): a dict with 'rate' (Hz), 'units', 'time' (frames,)\n"
      "in s, and 'markers': name -> (frames, 3) positions in the file's units (NaN where not seen).");
  m.def(
      "write_joint_angles",
      [](const Trial& t, const std::filesystem::path& path, const std::vector<std::string>& sides,
         const std::string& hip_centre, const LandmarkAssignment& assign, bool knee_flexion_negative) {
        const JointAnglesFormat format = joint_angles_format(path);
        if (knee_flexion_negative && format == JointAnglesFormat::csv) {
          throw py::value_error("knee_flexion_negative applies to .mot/.sto files only");
        }
        const JointAngles result = compute_angles(t, sides, hip_centre, assign);
        py::gil_scoped_release release;
        write_joint_angles(path, result, {knee_flexion_negative ? KneeFlexion::negative : KneeFlexion::positive});
      },
      py::arg("trial"), py::arg("path"), py::arg("sides") = std::vector<std::string>{"right", "left"},
      py::arg("hip_centre") = "femoral_head", py::arg("assign") = LandmarkAssignment{},
      py::arg("knee_flexion_negative") = false,
      "Guide chapter VII (the frame annex: joint angles): "
      "The joint angles of joint_angles() written as `vakhum pgd angles -o` does, by extension: .csv, or an\n"
      "OpenSim storage file .mot/.sto (docs/opensim.md: inDegrees=yes, columns hip_flexion_r, ...,\n"
      "knee_angle_r, ...); knee_flexion_negative gives gait2392's knee_angle sign. Degrees. Atomic.");
  m.def(
      "read_opensim_storage",
      [](const std::filesystem::path& path) {
        OpenSimStorage storage;
        {
          py::gil_scoped_release release;
          storage = read_opensim_storage(path);
        }
        py::dict result;
        result["name"] = storage.name;
        result["in_degrees"] = storage.in_degrees;
        result["columns"] = storage.columns;
        const auto rows = static_cast<py::ssize_t>(storage.row_count());
        const auto columns = static_cast<py::ssize_t>(storage.columns.size());
        result["time"] = owning_array<double>(std::move(storage.time), {rows}, {1});
        result["values"] = owning_array<double>(std::move(storage.values), {rows, columns}, {columns, 1});
        return result;
      },
      py::arg("path"),
      "Guide chapter VI (trials exchanged with OpenSim): "
      "Reads an OpenSim storage file (.mot/.sto, docs/opensim.md): a dict with 'name', 'in_degrees',\n"
      "'columns' (the labels after time), 'time' (rows,) in s and 'values' (rows, columns).");
  m.def("smooth_trial", &smooth_trial, py::arg("trial"), py::arg("cutoff_hz"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter VI (§6.4, the smoothed trials): "
        "The trial with every DOF record low-pass filtered (the 'sm' simulations of vakhum_simulation):\n"
        "order-2 Butterworth, forward and backward, as scipy.signal.filtfilt; rotations through\n"
        "continuous quaternions (kinematics/smoothing.h).");
  m.def("segment_of_landmark",
        [](std::string_view landmark, const LandmarkAssignment& assign) { return segment_of_landmark(landmark, assign); },
        py::arg("landmark"), py::arg("assign") = LandmarkAssignment{},
        "The segment code of a CAL landmark (guide §6.1, Table 4), or '' if it has none.");
  m.def("segment_name", [](std::string_view code) { return std::string(segment_name(code)); }, py::arg("code"),
        "Guide chapter VI (Table 4, the segment codes): "
        "'IPE' -> 'pelvis', 'RTH' -> 'right thigh', ...");
  m.attr("segment_codes") = py::tuple(py::cast(std::vector<std::string>(segment_codes.begin(), segment_codes.end())));
}

}  // namespace vakhum::python
