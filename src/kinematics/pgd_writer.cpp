// PGD writer: the canonical form of docs/pgd-format.md.
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/kinematics/pgd.h"

namespace vakhum {
namespace {

void append_header(std::string& out, std::string_view tag, const std::string& fields) {
  out += '!';
  out += tag;
  if (!fields.empty()) {
    out += ' ';
    out += fields;
  }
}

void append_numbers(std::string& out, const double* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += ' ';
    out += format_exact(values[i], 6);
  }
  out += '\n';
}

struct RecordWriter {
  std::string& out;

  void operator()(const CalRecord& cal) const {
    append_header(out, "CAL" + cal.landmark, cal.header_fields);
    out += '\n';
    append_numbers(out, cal.position.data(), 3);
  }
  void operator()(const UrpRecord& urp) const {
    append_header(out, (urp.popurp ? "POPURP" : "URP") + urp.segment, urp.header_fields);
    out += '\n';
    const double six[6] = {urp.rotation_vector.x(), urp.rotation_vector.y(), urp.rotation_vector.z(),
                           urp.position.x(),        urp.position.y(),        urp.position.z()};
    append_numbers(out, six, 6);
  }
  void operator()(const DofRecord& dof) const {
    append_header(out, "DOF" + dof.segment, dof.header_fields);
    out += ';' + std::to_string(dof.frame_count()) + "; " + format_exact(dof.interval, 3) + "; " +
           format_exact(dof.third_field, 3) + '\n';
    for (std::size_t frame = 0; frame < dof.frame_count(); ++frame) {
      out += ' ';
      append_numbers(out, dof.rows.data() + 6 * frame, 6);
    }
  }
  void operator()(const RawRecord& raw) const {
    for (const auto& line : raw.lines) {
      out += line;
      out += '\n';
    }
  }
};

}  // namespace

std::string format_pgd(const Trial& trial) {
  std::string out;
  for (const auto& line : trial.preamble) {
    out += line;
    out += '\n';
  }
  for (const auto& record : trial.records) std::visit(RecordWriter{out}, record);
  return out;
}

void write_pgd(const Trial& trial, const std::filesystem::path& path) { write_file_atomically(path, format_pgd(trial)); }

}  // namespace vakhum
