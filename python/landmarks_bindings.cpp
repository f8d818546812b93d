// Chapter VII: landmark tables (Tables 4, 6, 7, 8; docs/landmark-tables.md),
// anatomical frames (§7.2 Eq. 10-12 with the §7.3 recipes), the table
// re-expressed in those frames (Table 6 -> Table 7) and reordered into the
// manual layout (Table 7 -> Table 8): what `vakhum landmarks frames`,
// `reframe` and `reorder` do, with the same library calls.
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "vakhum/landmarks/anatomical_frame.h"
#include "vakhum/landmarks/landmark_table.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/landmarks/reframe.h"
#include "vakhum/landmarks/reorder.h"
#include "vakhum/landmarks/table_frame.h"

namespace vakhum::python {
namespace {

using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A column of the table's rows as a strided view (no copy): the rows are
// LandmarkRow structs, so the stride is one struct.
py::array_t<int> row_column(py::object self, int LandmarkRow::*member) {
  static_assert(sizeof(LandmarkRow) % sizeof(int) == 0);
  auto& table = self.cast<LandmarkTable&>();
  const auto n = static_cast<py::ssize_t>(table.rows.size());
  int* first = table.rows.empty() ? nullptr : &(table.rows.front().*member);
  return view<int>(first, {n}, {static_cast<py::ssize_t>(sizeof(LandmarkRow) / sizeof(int))}, self);
}

// The protocol argument: "virtual", "manual", or None (inferred from the
// table's layout, as the CLI without --protocol).
Protocol protocol_of(const LandmarkTable& table, const std::optional<std::string>& name) {
  if (!name) return infer_protocol(table);
  if (*name == "virtual") return Protocol::virtual_palpation;
  if (*name == "manual") return Protocol::manual_palpation;
  throw py::value_error("unknown protocol '" + *name + "': expected 'virtual', 'manual' or None");
}

std::string frame_name(LandmarkFrame frame) {
  switch (frame) {
    case LandmarkFrame::anatomical: return "anatomical";
    case LandmarkFrame::global: return "global";
    case LandmarkFrame::unknown: break;
  }
  return "unknown";
}

}  // namespace

void bind_landmarks(py::module_& m) {
  py::class_<LandmarkTable> table(
      m, "LandmarkTable",
      "A landmark table of guide chapter VII (Tables 4, 6, 7, 8; docs/landmark-tables.md): one row per\n"
      "anatomical landmark with its number N, acronym, body B, status S (manual layout only) and\n"
      "position X Y Z in mm, sorted by N. Bodies: virtual palpation (Tables 6, 7) 1 pelvis, 2-5 right\n"
      "thigh, shank, foot, patella, 6-9 left; manual palpation (Tables 4, 8) 1 pelvis, 2-4 right thigh,\n"
      "shank, foot, 5-7 left. numbers, bodies, statuses and positions are views of the rows (no copy).");
  table
      .def_readonly("has_status", &LandmarkTable::has_status, "True when the table has an S column (manual layout).")
      .def("__len__", [](const LandmarkTable& t) { return t.rows.size(); })
      .def_property_readonly(
          "names",
          [](const LandmarkTable& t) {
            std::vector<std::string> names;
            for (const LandmarkRow& row : t.rows) names.push_back(row.name);
            return names;
          },
          "The acronyms with their side letter ('RAS', 'LME', 'IS2'), in row order.")
      .def_property_readonly(
          "numbers",
          [](py::object self) { return row_column(self, &LandmarkRow::number); },
          "N of every row, shape (n,) int32: a strided view of the table (no copy).")
      .def_property_readonly(
          "bodies",
          [](py::object self) { return row_column(self, &LandmarkRow::body); },
          "B of every row, shape (n,) int32: a strided view of the table (no copy).")
      .def_property_readonly(
          "statuses",
          [](py::object self) -> py::object {
            if (!self.cast<const LandmarkTable&>().has_status) return py::none();
            return row_column(self, &LandmarkRow::status);
          },
          "S of every row (§7.3 summary: 1 measured, 0 midpoint of the two previous rows, 2 a neighbour's\n"
          "landmark), shape (n,) int32, a view; None for a table without an S column.")
      .def_property_readonly(
          "positions",
          [](py::object self) {
            auto& t = self.cast<LandmarkTable&>();
            static_assert(sizeof(LandmarkRow) % sizeof(double) == 0);
            const auto n = static_cast<py::ssize_t>(t.rows.size());
            double* first = t.rows.empty() ? nullptr : t.rows.front().position.data();
            return view<double>(first, {n, 3}, {static_cast<py::ssize_t>(sizeof(LandmarkRow) / sizeof(double)), 1}, self);
          },
          "X Y Z of every row, shape (n, 3), mm: a strided view of the table's rows (no copy; .base is the\n"
          "table), so that writing to it changes the table.")
      .def_property_readonly("distinct_bodies", &table_bodies, "The distinct body numbers B, ascending.")
      .def(
          "position",
          [](py::object self, std::string_view name, int body, bool neighbour) -> py::object {
            const LandmarkRow* row = find_landmark(self.cast<const LandmarkTable&>(), name, body, neighbour);
            if (row == nullptr) return py::none();
            return view<double>(const_cast<double*>(row->position.data()), {3}, {1}, self);
          },
          py::arg("name"), py::arg("body"), py::arg("neighbour") = false,
          "The position (3,) mm of the row named `name` in body `body` (a view), or None. neighbour=True\n"
          "takes the status-2 row (a neighbouring segment's landmark, e.g. Table 4's RAC in the thigh);\n"
          "InputError when two rows qualify.")
      .def("__repr__", [](const LandmarkTable& t) {
        return "<vakhum.LandmarkTable " + std::to_string(t.rows.size()) + " rows" + (t.has_status ? ", with S" : "") +
               ">";
      });

  m.def("read_landmark_table", &read_landmark_table, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads a landmark table (guide chapter VII): the canonical TSV (N Name B [S] X Y Z) or a table as\n"
        "the guide prints it (Tables 4, 6, 7, 8: groups of columns side by side). ParseError with file:line.");
  m.def("parse_landmark_table", &parse_landmark_table, py::arg("text"), py::arg("source_name") = "<string>",
        py::call_guard<py::gil_scoped_release>(),
        "Guide chapter VII (Table 6, the landmark files): "
        "Parses landmark table text (the formats of read_landmark_table); source_name names it in errors.");
  m.def("format_landmark_table", &format_landmark_table, py::arg("table"), py::call_guard<py::gil_scoped_release>(),
        "Guide chapter VII (Table 6, the landmark files): "
        "The canonical TSV of a table (docs/landmark-tables.md): header, rows by N, mm rounded to 1e-6.");
  m.def("write_landmark_table", &write_landmark_table, py::arg("table"), py::arg("path"),
        py::call_guard<py::gil_scoped_release>(), "Guide chapter VII (Table 6, the landmark files): "
                                                  "Writes the canonical TSV of a table, atomically.");
  m.def(
      "infer_protocol", [](const LandmarkTable& t) { return std::string(protocol_name(infer_protocol(t))); },
      py::arg("table"),
      "§7.1: 'virtual' (virtual palpation in one CT frame, 9 bodies, no S column: Table 6) or 'manual'\n"
      "(manual palpation, 7 bodies with an S column: Table 4), as the table's layout implies.\n"
      "InputError when the layout is neither.");
  m.def(
      "landmark_table_frame",
      [](const LandmarkTable& t) {
        const LandmarkFrameEvidence evidence = landmark_table_frame(t);
        return py::make_tuple(frame_name(evidence.frame), evidence.reason);
      },
      py::arg("table"),
      "§7.1-7.3: (frame, reason), frame 'anatomical' when every body is in its own anatomical frame\n"
      "(Tables 7, 8: each AF built from the body's landmarks is the identity), 'global' when one is not\n"
      "(Tables 4, 6), 'unknown' when no body can be judged.");

  py::class_<AnatomicalFrame>(m, "AnatomicalFrame",
                              "A segment's anatomical frame (guide §7.2 Eq. 10-12, the §7.3 recipes) in the frame of\n"
                              "the table it was built from: p_table = rotation @ p_AF + origin, mm.")
      .def_readonly("segment", &AnatomicalFrame::segment, "§7.3 acronym: IPELVI, RTHIGH, ..., RPATEL, LPATEL.")
      .def_readonly("description", &AnatomicalFrame::description, "'pelvis', 'right thigh', ...")
      .def_readonly("body", &AnatomicalFrame::body, "B of the table's layout.")
      .def_property_readonly(
          "origin",
          [](py::object self) {
            auto& f = self.cast<AnatomicalFrame&>();
            return view<double>(f.anatomical_to_table.translation.data(), {3}, {1}, self);
          },
          "The AF origin (3,) in the table's frame, mm (a view).")
      .def_property_readonly(
          "rotation",
          [](py::object self) {
            auto& f = self.cast<AnatomicalFrame&>();
            return view<double>(f.anatomical_to_table.rotation.data(), {3, 3}, {1, 3}, self);
          },
          "Rot_AF (3, 3) of Eq. 12: its columns are the unit axes X, Y, Z of the AF in the table's frame\n"
          "(a view of the column-major matrix).")
      .def_property_readonly(
          "matrix", [](const AnatomicalFrame& f) { return to_matrix4(f.anatomical_to_table); },
          "The 4 x 4 anatomical_to_table transform [Rot_AF origin; 0 0 0 1], mm.")
      .def("__repr__", [](const AnatomicalFrame& f) {
        return "<vakhum.AnatomicalFrame " + f.segment + " (" + f.description + "), body " + std::to_string(f.body) + ">";
      });

  m.def(
      "anatomical_rotation",
      [](const InputArray& points, const std::optional<InputArray>& final_rotation) {
        if (points.ndim() != 2 || points.shape(0) != 5 || points.shape(1) != 3) {
          throw py::value_error("anatomical_rotation: expected the points P1..P5 of Eq. 10-11 as shape (5, 3)");
        }
        std::array<Eigen::Vector3d, 5> p;
        for (int k = 0; k < 5; ++k) p[k] = {points.at(k, 0), points.at(k, 1), points.at(k, 2)};
        Eigen::Matrix3d plus = Eigen::Matrix3d::Identity();
        if (final_rotation) {
          if (final_rotation->ndim() != 2 || final_rotation->shape(0) != 3 || final_rotation->shape(1) != 3) {
            throw py::value_error("anatomical_rotation: final_rotation (Rot+) must be 3 x 3");
          }
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) plus(i, j) = final_rotation->at(i, j);
        }
        return to_numpy(anatomical_rotation(p, plus, "anatomical_rotation"));
      },
      py::arg("points"), py::arg("final_rotation") = py::none(),
      "Eq. 10-12 on five points (5, 3), mm: A = |P2 - P1|, B = |P3 - P2|, X = |A x B|, R = |P5 - P4|,\n"
      "Y = |X x R|, Z = X x Y, Rot_AF = [X Y Z] @ final_rotation (Rot+ of §7.3, default identity).\n"
      "InputError for coincident or collinear points.");
  m.def(
      "anatomical_frames",
      [](const LandmarkTable& t, const std::optional<std::string>& protocol) {
        return anatomical_frames(t, protocol_of(t, protocol));
      },
      py::arg("table"), py::arg("protocol") = py::none(),
      "Every segment's anatomical frame (Eq. 10-12 with the §7.3 recipes), in body order, as\n"
      "`vakhum landmarks frames` prints them. protocol: 'virtual' (Table 6 layout, thigh on FH), 'manual'\n"
      "(Table 4 layout, thigh on the status-2 AC) or None (inferred from the layout).");
  m.def(
      "reframe_landmarks",
      [](const LandmarkTable& t, const std::optional<std::string>& protocol) {
        const Protocol chosen = protocol_of(t, protocol);
        py::gil_scoped_release release;
        return reframe_landmarks(t, chosen);
      },
      py::arg("table"), py::arg("protocol") = py::none(),
      "§7.1: every landmark re-expressed in its segment's anatomical frame, p_AF = Rot_AF^T (p - origin),\n"
      "mm: Table 6 -> Table 7 (virtual), Table 4 -> Table 5 (manual); N, Name, B and S kept. As\n"
      "`vakhum landmarks reframe` (protocol as in anatomical_frames).");
  m.def(
      "reframe_landmarks",
      [](const LandmarkTable& t, const std::vector<AnatomicalFrame>& frames) { return reframe_landmarks(t, frames); },
      py::arg("table"), py::arg("frames"), py::call_guard<py::gil_scoped_release>(),
      "§7.1: every row re-expressed in the given frame of its body, p_AF = Rot_AF^T (p - origin), mm.\n"
      "InputError for a row whose body has no frame.");
  m.def(
      "reorder_to_manual_layout",
      [](const LandmarkTable& anatomical, const std::optional<LandmarkTable>& global_table) {
        return reorder_to_manual_layout(anatomical, global_table ? &*global_table : nullptr);
      },
      py::arg("anatomical"), py::arg("global_table") = py::none(), py::call_guard<py::gil_scoped_release>(),
      "§7.1, Table 7 -> Table 8: a virtual-palpation table in anatomical frames reordered into the 77 rows\n"
      "of the manual layout with an S column (1 measured, 0 midpoint, 2 a neighbour's landmark in this\n"
      "frame), mm. The status-2 rows need global_table, the same subject in the CT frame (Table 6);\n"
      "without it they and their midpoints are left out. As `vakhum landmarks reorder [--global]`.\n"
      "InputError when the tables are swapped or a landmark is missing.");
}

}  // namespace vakhum::python
