#include "checkpoint_file.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

namespace {

constexpr char magic[] = "boilcht checkpoint\n";
constexpr std::size_t magic_size = sizeof(magic) - 1;

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void put_vector(std::string& out, const std::vector<double>& v) {
  put(out, static_cast<std::uint64_t>(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

// Reads forward through the payload; every read is bounds-checked.
class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value{};
    need(sizeof(T));
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::vector<double> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(double)) throw std::invalid_argument("truncated");
    std::vector<double> v(n);
    std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return v;
  }
  std::size_t position() const { return at_; }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::invalid_argument("truncated");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& c) {
  std::string out(magic, magic_size);
  put(out, checkpoint_version);
  put(out, c.scene_fingerprint);
  put(out, c.frames_written);
  put(out, c.time_s);
  put(out, c.windows);
  put(out, c.heater_steps);
  put_vector(out, c.heater_state);
  put_vector(out, c.heater_top_flux_W_m2);
  put(out, fnv1a(out));
  write_file_atomically(file, out);
}

RunCheckpoint read_checkpoint(const std::filesystem::path& file, std::uint64_t scene_fingerprint) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::invalid_argument("no checkpoint file");
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  if (bytes.size() < magic_size + sizeof(std::uint32_t) + sizeof(std::uint64_t) ||
      bytes.compare(0, magic_size, magic) != 0) {
    throw std::invalid_argument("not a boilcht checkpoint");
  }
  const std::string body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + magic_size, sizeof(version));
  if (version != checkpoint_version) {
    throw std::invalid_argument(
        fmt::format("format version {}, this boilcht reads version {}", version, checkpoint_version));
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof(stored));
  if (stored != fnv1a(body)) throw std::invalid_argument("corrupt (checksum mismatch)");
  const std::string payload = body.substr(magic_size + sizeof(std::uint32_t));
  Reader r(payload);
  RunCheckpoint c;
  try {
    c.scene_fingerprint = r.get<std::uint64_t>();
    c.frames_written = r.get<std::uint64_t>();
    c.time_s = r.get<double>();
    c.windows = r.get<std::int64_t>();
    c.heater_steps = r.get<std::int64_t>();
    c.heater_state = r.get_vector();
    c.heater_top_flux_W_m2 = r.get_vector();
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("corrupt (truncated)");
  }
  if (r.position() != payload.size()) throw std::invalid_argument("corrupt (trailing bytes)");
  if (c.scene_fingerprint != scene_fingerprint) {
    throw std::invalid_argument("written for another scene (the resolved scene differs: same file and --set "
                                "values are needed)");
  }
  return c;
}

}  // namespace boilcht::output
