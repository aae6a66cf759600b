#include "io/checkpoint.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <fstream>

#include "io/atomic_file.hpp"

namespace fibresph::io {

namespace fs = std::filesystem;

namespace {
template <class T>
constexpr bool is_eigen = std::is_base_of_v<Eigen::DenseBase<T>, T>;

constexpr char magic[8] = {'F', 'S', 'P', 'H', 'C', 'K', 'P', 'T'};

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    if (size > 0) bytes.append(static_cast<const char*>(data), size);  // an empty array's data() may be null
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    put_bytes(s.data(), s.size());
  }
  template <class Matrix>
  void put_matrix(const Matrix& m) {
    put<std::int64_t>(m.rows());
    put<std::int64_t>(m.cols());
    put_bytes(m.data(), sizeof(typename Matrix::Scalar) * m.size());
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    put_bytes(v.data(), sizeof(T) * v.size());
  }
  std::string bytes;
};

class Reader {
 public:
  Reader(const std::string& bytes, const fs::path& path) : bytes_(bytes), path_(path) {}
  template <class T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    check(n);
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  template <class Matrix>
  void get_matrix(Matrix& m, std::int64_t rows_expected) {
    const auto rows = get<std::int64_t>(), cols = get<std::int64_t>();
    if (rows != rows_expected || cols < 0) fail("an array has " + std::to_string(rows) + " rows, expected " + std::to_string(rows_expected));
    m.resize(rows, cols);
    take(m.data(), sizeof(typename Matrix::Scalar) * m.size());
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    check(n * sizeof(T));
    v.resize(n);
    take(v.data(), sizeof(T) * n);
  }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError("checkpoint '" + path_.string() + "': " + why);
  }

 private:
  void check(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("truncated (its contents end early)");
  }
  void take(void* out, std::size_t n) {
    check(n);
    if (n == 0) return;  // an empty array's data() may be null, which memcpy must not see
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  fs::path path_;
  std::size_t at_ = 0;
};

void put_preconditioner(Writer& w, const KeptPreconditioner& kept) {
  w.put_vector(kept.row_start);
  w.put_vector(kept.column);
  w.put_vector(kept.value);
  w.put_vector(kept.fresh_iterations);
  w.put<std::int32_t>(kept.extra_iterations);
}

std::uint32_t crc_of(const std::string& bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  std::size_t at = 0;
  while (at < bytes.size()) {  // crc32 takes lengths as uInt
    const auto n = static_cast<uInt>(std::min<std::size_t>(bytes.size() - at, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), n);
    at += n;
  }
  return static_cast<std::uint32_t>(crc);
}
}  // namespace

template <int D>
void write_checkpoint(const fs::path& path, const std::string& scene_name, const ParticleSet<D>& p,
                      const SimulationState& s) {
  Writer w;
  w.put_string(scene_name);
  w.put(s.time);
  w.put<std::int64_t>(s.step);
  w.put<std::int64_t>(s.frame);
  w.put(s.next_frame);
  std::vector<std::uint8_t> opened(s.opened.begin(), s.opened.end());
  w.put_vector(opened);
  w.put(s.resting_since);
  w.put<std::uint8_t>(s.pressure_initialised);
  w.put<std::uint8_t>(s.symmetric_gradient);
  w.put(s.spilled_mass);
  w.put(s.start_mass);
  w.put(s.wall_seconds);
  put_preconditioner(w, s.pressure_preconditioner);
  put_preconditioner(w, s.viscous_preconditioner);
  w.put<std::int64_t>(p.fluid_count);
  for_each_field(
      [&](const FieldInfo& field, const auto& array) {
        if (field.scratch) return;
        if constexpr (is_eigen<std::decay_t<decltype(array)>>) w.put_matrix(array);
        else w.put_vector(array);
      },
      p);

  std::string file(magic, sizeof magic);
  const std::uint32_t version = checkpoint_format_version, dimension = D;
  const std::uint64_t size = w.bytes.size();
  const std::uint32_t crc = crc_of(w.bytes);
  file.append(reinterpret_cast<const char*>(&version), 4);
  file.append(reinterpret_cast<const char*>(&dimension), 4);
  file.append(reinterpret_cast<const char*>(&size), 8);
  file += w.bytes;
  file.append(reinterpret_cast<const char*>(&crc), 4);
  write_atomically(path, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(file.data(), static_cast<std::streamsize>(file.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write checkpoint '" + path.string() + "' (disk full?)");
  });
}

namespace {

// The payload of a checkpoint file, after its header (magic, version, dimension, size) and its
// checksum have been checked.
std::string checked_payload(const fs::path& path, int run_dimension) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint '" + path.string() + "': cannot open it");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](const std::string& why) { throw CheckpointError("checkpoint '" + path.string() + "': " + why); };
  constexpr std::size_t header = sizeof magic + 4 + 4 + 8;
  if (file.size() < sizeof magic || std::memcmp(file.data(), magic, sizeof magic) != 0) fail("not a fibresph checkpoint");
  if (file.size() < header) fail("truncated (no complete header)");
  std::uint32_t version, dimension;
  std::uint64_t size;
  std::memcpy(&version, file.data() + 8, 4);
  std::memcpy(&dimension, file.data() + 12, 4);
  std::memcpy(&size, file.data() + 16, 8);
  if (version != checkpoint_format_version)
    fail("format version " + std::to_string(version) + ", this fibresph reads version " + std::to_string(checkpoint_format_version));
  if (dimension != static_cast<std::uint32_t>(run_dimension))
    fail("a " + std::to_string(dimension) + "D checkpoint, the run is " + std::to_string(run_dimension) + "D");
  if (file.size() < header + size + 4)
    fail("truncated (" + std::to_string(file.size()) + " bytes, expected " + std::to_string(header + size + 4) + ")");
  if (file.size() > header + size + 4) fail("has " + std::to_string(file.size() - header - size - 4) + " bytes too many");
  const std::string payload = file.substr(header, size);
  std::uint32_t crc;
  std::memcpy(&crc, file.data() + header + size, 4);
  if (crc != crc_of(payload)) fail("checksum mismatch (the file is corrupted)");
  return payload;
}

// A kept preconditioner's matrix goes to hypre as it is: its rows must be whole and its columns
// in range, or the resumed run would read past its arrays.
void get_preconditioner(Reader& r, KeptPreconditioner& kept) {
  r.get_vector(kept.row_start);
  r.get_vector(kept.column);
  r.get_vector(kept.value);
  r.get_vector(kept.fresh_iterations);
  kept.extra_iterations = r.get<std::int32_t>();
  if (kept.empty()) {
    if (!kept.column.empty() || !kept.value.empty()) r.fail("a kept preconditioner's matrix without rows");
    return;
  }
  const int n = kept.rows();
  const auto& start = kept.row_start;
  const auto& column = kept.column;
  bool whole = start.front() == 0 && static_cast<std::size_t>(start.back()) == column.size() &&
               column.size() == kept.value.size();
  // Each row holds its diagonal entry first, as the solver wrote it (and as BoomerAMG reads it).
  for (int row = 0; whole && row < n; ++row) whole = start[row] < start[row + 1] && column[start[row]] == row;
  for (int c : column) whole = whole && c >= 0 && c < n;
  if (!whole) r.fail("a kept preconditioner's matrix is not a whole " + std::to_string(n) + "-row matrix");
  for (double v : kept.value)
    if (!std::isfinite(v)) r.fail("a kept preconditioner's matrix has a non-finite entry");
  constexpr int most_iterations = 1 << 24;
  bool counts = kept.extra_iterations >= 0 && kept.extra_iterations < most_iterations;
  for (int i : kept.fresh_iterations) counts = counts && i >= 0 && i < most_iterations;
  if (!counts) r.fail("a kept preconditioner's iteration counts are out of range");
}

void read_state(Reader& r, SimulationState& s) {
  s.time = r.get<double>();
  s.step = r.get<std::int64_t>();
  s.frame = r.get<std::int64_t>();
  s.next_frame = r.get<double>();
  std::vector<std::uint8_t> opened;
  r.get_vector(opened);
  s.opened.assign(opened.begin(), opened.end());
  s.resting_since = r.get<double>();
  s.pressure_initialised = r.get<std::uint8_t>() != 0;
  s.symmetric_gradient = r.get<std::uint8_t>() != 0;
  s.spilled_mass = r.get<double>();
  s.start_mass = r.get<double>();
  s.wall_seconds = r.get<double>();
  get_preconditioner(r, s.pressure_preconditioner);
  get_preconditioner(r, s.viscous_preconditioner);
}

template <int D>
void read_particle_arrays(Reader& r, ParticleSet<D>& p) {
  p.fluid_count = static_cast<int>(r.get<std::int64_t>());
  // Arrays of one column per particle have D rows; vectors have as many as the particles they cover.
  const auto rows_of = [&](FieldExtent extent) -> std::int64_t {
    const std::int64_t n = p.position.cols();
    return extent == FieldExtent::fluid ? p.fluid_count : extent == FieldExtent::boundary ? n - p.fluid_count : n;
  };
  for_each_field(
      [&](const FieldInfo& field, auto& array) {
        if (field.scratch) return;
        using Array = std::decay_t<decltype(array)>;
        if constexpr (is_eigen<Array>) r.get_matrix(array, Array::ColsAtCompileTime == 1 ? rows_of(field.extent) : static_cast<std::int64_t>(Array::RowsAtCompileTime));
        else r.get_vector(array);
      },
      p);
}

template <int D>
void check_particle_arrays(const Reader& r, const ParticleSet<D>& p) {
  const auto n = p.position.cols();
  if (!r.done()) r.fail("has data after the particle arrays");
  if (static_cast<long>(p.kind.size()) != n || p.velocity.cols() != n) r.fail("particle arrays of different lengths");
  if (!p.inclusions.empty() && (static_cast<int>(p.inclusion_id.size()) != p.fluid_count || p.inclusion_offset.cols() != p.fluid_count))
    r.fail("inclusion arrays of the wrong length");
  for (int id : p.inclusion_id)
    if (id >= static_cast<int>(p.inclusions.size())) r.fail("a particle of an inclusion that is not there");
}

}  // namespace

template <int D>
Checkpoint<D> read_checkpoint(const fs::path& path) {
  const std::string payload = checked_payload(path, D);
  Reader r(payload, path);
  Checkpoint<D> c;
  c.scene_name = r.get_string();
  read_state(r, c.state);
  read_particle_arrays(r, c.particles);
  check_particle_arrays(r, c.particles);
  return c;
}

CheckpointStore::CheckpointStore(fs::path run_dir, int keep) : dir_(std::move(run_dir) / "checkpoint"), keep_(keep) {}

template <int D>
fs::path CheckpointStore::save(const std::string& scene_name, const ParticleSet<D>& particles, const SimulationState& state) {
  fs::create_directories(dir_);
  char name[48];
  std::snprintf(name, sizeof name, "step_%010ld.ckpt", state.step);
  const fs::path path = dir_ / name;
  write_checkpoint(path, scene_name, particles, state);
  const auto all = list();
  for (std::size_t i = keep_; i < all.size(); ++i) fs::remove(all[i]);
  return path;
}

std::vector<fs::path> CheckpointStore::list() const {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir_)) return files;
  for (const auto& entry : fs::directory_iterator(dir_))
    if (entry.path().extension() == ".ckpt" && entry.path().filename().string().rfind("step_", 0) == 0)
      files.push_back(entry.path());
  std::sort(files.rbegin(), files.rend());  // zero-padded step numbers: newest first
  return files;
}

template <int D>
Checkpoint<D> CheckpointStore::newest_valid(std::vector<std::string>* refused) const {
  for (const auto& path : list()) {
    try {
      return read_checkpoint<D>(path);
    } catch (const CheckpointError& error) {
      if (refused) refused->push_back(error.what());
    }
  }
  throw CheckpointError("no valid checkpoint in '" + dir_.string() + "'");
}

template void write_checkpoint<2>(const fs::path&, const std::string&, const ParticleSet<2>&, const SimulationState&);
template void write_checkpoint<3>(const fs::path&, const std::string&, const ParticleSet<3>&, const SimulationState&);
template Checkpoint<2> read_checkpoint<2>(const fs::path&);
template Checkpoint<3> read_checkpoint<3>(const fs::path&);
template fs::path CheckpointStore::save<2>(const std::string&, const ParticleSet<2>&, const SimulationState&);
template fs::path CheckpointStore::save<3>(const std::string&, const ParticleSet<3>&, const SimulationState&);
template Checkpoint<2> CheckpointStore::newest_valid<2>(std::vector<std::string>*) const;
template Checkpoint<3> CheckpointStore::newest_valid<3>(std::vector<std::string>*) const;

}  // namespace fibresph::io
