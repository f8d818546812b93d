#include "vakhum/kinematics/pose_table.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string_view>

#include "vakhum/io/parallel.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/reference_posture.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

constexpr std::size_t block_frames = 512;  // a block's CSV text is about 600 kB: it is written from the cache

// The segments' DOF records and URPs, for Eq. 5 at any of their frames
// (without landmarks: the poses alone), and the largest frame count.
std::vector<MovingSegmentLandmarks> moving_segments(const Trial& trial, const std::vector<std::string>& segments,
                                                    std::size_t& frames) {
  std::vector<MovingSegmentLandmarks> result;
  frames = 0;
  for (const std::string& segment : segments) {
    result.push_back({segment, &segment_dof(trial, segment), reference_pose(trial, segment), {}});
    frames = std::max(frames, result.back().dof->frame_count());
  }
  return result;
}

// A block of output bytes, grown (never shrunk, never zero-filled) to hold
// what it is asked to: one per thread, reused block after block.
class ByteBuffer {
 public:
  char* reserve(std::size_t used, std::size_t more) {
    if (used + more > capacity_) {
      const std::size_t capacity = std::max(used + more, 2 * capacity_);
      std::unique_ptr<char[]> grown(new char[capacity]);
      if (used > 0) std::memcpy(grown.get(), bytes_.get(), used);
      bytes_ = std::move(grown);
      capacity_ = capacity;
    }
    return bytes_.get() + used;
  }
  std::string_view view(std::size_t used) const { return {bytes_.get(), used}; }

 private:
  std::unique_ptr<char[]> bytes_;
  std::size_t capacity_ = 0;
};

// Blocks of frames [b * block_frames, ...) are filled by `fill(begin, end,
// buffer) -> bytes` on every thread, and written in order as they are done.
template <class Fill>
void write_frame_blocks(AtomicOutput& out, std::size_t frames, const ProgressCallback& progress, const Fill& fill) {
  const std::size_t blocks = (frames + block_frames - 1) / block_frames;
  const std::size_t threads = std::min(default_thread_count(), std::max<std::size_t>(blocks, 1));
  std::vector<ByteBuffer> buffers(threads);
  std::vector<std::size_t> used(threads);
  parallel_ordered(
      blocks, threads,
      [&](std::size_t block, std::size_t thread) {
        const std::size_t begin = block * block_frames;
        used[thread] = fill(begin, std::min(frames, begin + block_frames), buffers[thread]);
      },
      [&](std::size_t block, std::size_t thread) {
        out.write(buffers[thread].view(used[thread]));
        if (progress) progress(std::min(frames, (block + 1) * block_frames), frames);
      });
  if (progress) progress(frames, frames);
}

// The longest CSV row: the prefix and 12 numbers of at most max_fixed_chars.
std::size_t max_csv_row(const std::vector<MovingSegmentLandmarks>& segments) {
  std::size_t longest_code = 0;
  for (const MovingSegmentLandmarks& segment : segments) longest_code = std::max(longest_code, segment.segment.size());
  return 24 + longest_code + 14 * (max_fixed_chars + 1);
}

// CSV rows of frames [begin, end), formatted straight into the buffer.
std::size_t fill_csv(const std::vector<MovingSegmentLandmarks>& segments, std::size_t begin, std::size_t end,
                     ByteBuffer& buffer) {
  const std::size_t row_limit = max_csv_row(segments);
  std::size_t used = 0;
  char* p = buffer.reserve(0, (end - begin) * segments.size() * 192 + row_limit);
  char frame_time[24 + max_fixed_chars];  // "frame,time," of frame n, kept while the interval is the same
  std::size_t frame_time_size = 0;
  for (std::size_t n = begin; n < end; ++n) {
    double frame_time_interval = std::numeric_limits<double>::quiet_NaN();
    for (const MovingSegmentLandmarks& segment : segments) {
      if (n >= segment.dof->frame_count()) continue;
      used = static_cast<std::size_t>(p - buffer.view(0).data());
      p = buffer.reserve(used, row_limit);
      const RigidTransform pose = segment.reference_to_frame(n);
      if (!(segment.dof->interval == frame_time_interval)) {
        char* q = std::to_chars(frame_time, frame_time + 20, n + 1).ptr;
        *q++ = ',';
        q = write_fixed(q, static_cast<double>(n) * segment.dof->interval, 6);
        *q++ = ',';
        frame_time_size = static_cast<std::size_t>(q - frame_time);
        frame_time_interval = segment.dof->interval;
      }
      p = std::copy(frame_time, frame_time + frame_time_size, p);
      p = std::copy(segment.segment.begin(), segment.segment.end(), p);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          *p++ = ',';
          p = write_fixed(p, pose.rotation(i, j), 9);
        }
      }
      for (int i = 0; i < 3; ++i) {
        *p++ = ',';
        p = write_fixed(p, pose.translation[i], 6);  // mm
      }
      *p++ = '\n';
    }
  }
  return static_cast<std::size_t>(p - buffer.view(0).data());
}

// The 12 numbers of each segment at frames [begin, end), little-endian
// float64, NaN after a segment's last frame.
std::size_t fill_binary(const std::vector<MovingSegmentLandmarks>& segments, std::size_t begin, std::size_t end,
                        ByteBuffer& buffer) {
  const std::size_t bytes = (end - begin) * segments.size() * 12 * sizeof(double);
  char* p = buffer.reserve(0, bytes);
  for (std::size_t n = begin; n < end; ++n) {
    for (const MovingSegmentLandmarks& segment : segments) {
      double values[12];
      if (n < segment.dof->frame_count()) {
        const RigidTransform pose = segment.reference_to_frame(n);
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) values[3 * i + j] = pose.rotation(i, j);
          values[9 + i] = pose.translation[i];
        }
      } else {
        std::fill(values, values + 12, std::numeric_limits<double>::quiet_NaN());
      }
      if constexpr (std::endian::native == std::endian::big) {
        for (double& v : values) v = std::bit_cast<double>(__builtin_bswap64(std::bit_cast<std::uint64_t>(v)));
      }
      std::memcpy(p, values, sizeof values);
      p += sizeof values;
    }
  }
  return bytes;
}

// A Python string literal of a field name (numpy reads the header with
// ast.literal_eval).
std::string python_literal(std::string_view text) {
  std::string literal = "'";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\\' || c == '\'') {
      literal += '\\';
      literal += c;
    } else if (byte < 0x20 || byte > 0x7e) {
      static constexpr char hex[] = "0123456789abcdef";
      literal += "\\x";
      literal += hex[byte >> 4];
      literal += hex[byte & 15];
    } else {
      literal += c;
    }
  }
  return literal + "'";
}

// The .npy header as np.save writes it (numpy/lib/format.py): magic,
// version 1.0 (2.0 for a header over 64 kB), header length, then the
// array's description as a Python dict, 21 - digits(frames) spaces of room
// for a longer shape, and spaces and '\n' up to a multiple of 64 bytes.
std::string npy_header(const std::vector<MovingSegmentLandmarks>& segments, std::size_t frames) {
  std::string description = "{'descr': [";
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::string& code = segments[s].segment;
    for (std::size_t t = 0; t < s; ++t) {
      if (segments[t].segment == code) {
        throw InputError("segment " + code + " is listed twice: the fields of a .npy pose table are named by segment");
      }
    }
    description += (s > 0 ? ", (" : "(") + python_literal(code) + ", '<f8', (12,))";
  }
  const std::string shape = std::to_string(frames);
  description += "], 'fortran_order': False, 'shape': (" + shape + ",), }";
  description.append(shape.size() < 21 ? 21 - shape.size() : 0, ' ');
  const auto padding = [&](std::size_t prefix) { return 64 - (prefix + description.size() + 1) % 64; };
  const bool long_header = description.size() + 1 + padding(10) > 65535;  // magic 6, version 2, length 2 (or 4)
  description.append(padding(long_header ? 12 : 10), ' ');
  description += '\n';
  std::string header("\x93NUMPY", 6);
  header += long_header ? '\x02' : '\x01';
  header += '\0';
  const std::size_t length = description.size();
  for (std::size_t k = 0; k < (long_header ? 4u : 2u); ++k) header += static_cast<char>((length >> (8 * k)) & 0xff);
  return header + description;
}

}  // namespace

PoseTableFormat pose_table_format(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".csv") return PoseTableFormat::csv;
  if (extension == ".npy") return PoseTableFormat::npy;
  if (extension == ".bin") return PoseTableFormat::raw;
  throw InputError(path.string() + ": unknown pose table format '" + extension + "': expected .csv, .npy or .bin");
}

void write_pose_table(const Trial& trial, const std::vector<std::string>& segments,
                      const std::filesystem::path& path, PoseTableFormat format, const ProgressCallback& progress) {
  std::size_t frames = 0;
  const std::vector<MovingSegmentLandmarks> poses = moving_segments(trial, segments, frames);
  const std::string header = format == PoseTableFormat::npy ? npy_header(poses, frames) : std::string();
  AtomicOutput out(path);
  if (format == PoseTableFormat::csv) {
    out.write("frame,time,segment,r11,r12,r13,r21,r22,r23,r31,r32,r33,dx,dy,dz\n");
    write_frame_blocks(out, frames, progress, [&](std::size_t begin, std::size_t end, ByteBuffer& buffer) {
      return fill_csv(poses, begin, end, buffer);
    });
  } else {
    out.write(header);
    write_frame_blocks(out, frames, progress, [&](std::size_t begin, std::size_t end, ByteBuffer& buffer) {
      return fill_binary(poses, begin, end, buffer);
    });
  }
  out.commit();
}

void write_pose_table_csv(const Trial& trial, const std::vector<std::string>& segments,
                          const std::filesystem::path& path, const ProgressCallback& progress) {
  write_pose_table(trial, segments, path, PoseTableFormat::csv, progress);
}

}  // namespace vakhum
