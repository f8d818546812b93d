#include "vakhum/io/atomic_output.h"

#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>
#include <system_error>

#include "vakhum/io/input_file.h"

namespace vakhum {

static std::string system_message() { return std::strerror(errno); }

AtomicOutput::AtomicOutput(std::filesystem::path destination) : destination_(std::move(destination)) {
  std::random_device random;
  const auto suffix = std::to_string(random()) + ".tmp";
  temporary_ = destination_;
  temporary_ += "." + suffix;
  file_ = std::fopen(temporary_.c_str(), "wbx");
  if (file_ == nullptr) {
    const int error = errno;
    if (archive_location(destination_)) {  // guide chapter I: archives are read in place, never written
      throw std::invalid_argument(destination_.string() + ": cannot write into a zip archive: give a plain output path");
    }
    throw std::runtime_error(destination_.string() + ": cannot create output file: " + std::strerror(error));
  }
  // Small writes are buffered; large ones (the CSV writers' blocks) go
  // straight to the file without a copy.
  std::setvbuf(file_, nullptr, _IOFBF, 64 << 10);
}

AtomicOutput::~AtomicOutput() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicOutput::write(std::string_view bytes) {
  if (file_ == nullptr) throw std::logic_error("AtomicOutput::write after commit");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(destination_.string() + ": write failed: " + system_message());
  }
}

void AtomicOutput::commit() {
  if (file_ == nullptr) throw std::logic_error("AtomicOutput::commit called twice");
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code error;
  if (!flushed || !closed) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error(destination_.string() + ": write failed: " + system_message());
  }
  std::filesystem::rename(temporary_, destination_, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw std::runtime_error(destination_.string() + ": cannot rename output into place: " + error.message());
  }
}

void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes) {
  AtomicOutput out(destination);
  out.write(bytes);
  out.commit();
}

}  // namespace vakhum
