#include "dem/io/neighbor_list_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "dem/io/io_error.h"

namespace rollsim::dem::io {

namespace {

constexpr char kTag[16] = "rollsim-nlist 1";

// Records are written as their bytes. Eigen's fixed-size Vec3 and Quat are not trivially copyable by the
// standard's letter (user-written copy constructors) but are laid out as their packed doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Quat) == 4 * sizeof(double));
static_assert(sizeof(ContactHistory) == 7 * sizeof(double));
static_assert(std::is_trivially_copyable_v<NeighborStats>);

class Writer {
 public:
  explicit Writer(const std::filesystem::path& file) : file_(file), f_(std::fopen(file.c_str(), "wb")) {
    if (!f_) throw OutputError(file, std::strerror(errno));
  }
  ~Writer() {
    if (f_) std::fclose(f_);
  }
  void bytes(const void* data, std::size_t size) {
    if (size > 0 && std::fwrite(data, 1, size, f_) != size) throw OutputError(file_, "cannot write");
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  // count, element size, elements
  template <class T>
  void array(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    value(static_cast<std::uint64_t>(sizeof(T)));
    bytes(v.data(), v.size() * sizeof(T));
  }
  void finish() {
    bool ok = std::fflush(f_) == 0;
    ok = ::fsync(::fileno(f_)) == 0 && ok;
    ok = std::fclose(f_) == 0 && ok;
    f_ = nullptr;
    if (!ok) throw OutputError(file_, "cannot write");
  }

 private:
  std::filesystem::path file_;
  std::FILE* f_;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : file_(file), f_(std::fopen(file.c_str(), "rb")) {
    if (!f_) throw InputError(file, 0, std::strerror(errno));
  }
  ~Reader() { std::fclose(f_); }
  void bytes(void* data, std::size_t size) {
    if (size > 0 && std::fread(data, 1, size, f_) != size) fail("cut short");
  }
  template <class T>
  T value() {
    T v{};
    bytes(&v, sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> array(const char* what, std::uint64_t max_count) {
    const auto count = value<std::uint64_t>();
    const auto size = value<std::uint64_t>();
    if (size != sizeof(T)) fail(std::string(what) + ": written by another build (record size)");
    if (count > max_count) fail(std::string(what) + ": " + std::to_string(count) + " records, more than possible");
    std::vector<T> v(static_cast<std::size_t>(count));
    bytes(v.data(), v.size() * sizeof(T));
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(file_, 0, "not a rollsim neighbour-list file, or a damaged one: " + why);
  }
  bool at_end() { return std::fgetc(f_) == EOF; }

 private:
  std::filesystem::path file_;
  std::FILE* f_;
};

}  // namespace

void write_neighbor_lists(const std::filesystem::path& file, const State& s, const NeighborSearch& search) {
  Writer w(file);
  w.bytes(kTag, sizeof kTag);
  w.array(s.particles.id);
  w.array(search.build_positions());
  w.value(search.stats());
  const PairList& pl = s.pairs;
  w.array(pl.row_start);
  w.array(pl.partner);
  w.array(pl.r_star);
  w.array(pl.m_star);
  w.array(pl.history.records());  // whole records: the file does not depend on the slots a law keeps
  w.array(pl.touching);
  const WallContactList& wc = s.wall_contacts;
  w.array(wc.row_start);
  w.array(wc.wall);
  w.array(wc.feature);
  w.array(wc.history);
  w.array(wc.touching);
  std::vector<Vec3> wall_position;
  std::vector<Quat> wall_orientation;
  for (const WallState& ws : s.walls) {
    wall_position.push_back(ws.position_at_build);
    wall_orientation.push_back(ws.orientation_at_build);
  }
  w.array(wall_position);
  w.array(wall_orientation);
  w.finish();
}

void read_neighbor_lists(const std::filesystem::path& file, State& s, NeighborSearch& search) {
  Reader r(file);
  char tag[sizeof kTag];
  r.bytes(tag, sizeof tag);
  if (std::memcmp(tag, kTag, sizeof kTag) != 0) r.fail("no format tag");
  const std::size_t n = s.particles.size();
  if (r.array<ParticleId>("ids", n) != s.particles.id) r.fail("its particles are not the state's");
  std::vector<Vec3> at_build = r.array<Vec3>("build positions", n);
  const auto stats = r.value<NeighborStats>();
  // read into copies and put into the state only once the whole file is read: a damaged file changes nothing
  PairList pl;
  pl.row_start = r.array<std::int32_t>("pair rows", n + 1);
  const std::uint64_t max_pairs = 1ull << 40;
  pl.partner = r.array<ParticleIndex>("partners", max_pairs);
  const std::size_t pairs = pl.partner.size();
  pl.r_star = r.array<double>("r_star", pairs);
  pl.m_star = r.array<double>("m_star", pairs);
  pl.history.assign(r.array<ContactHistory>("pair histories", pairs));
  pl.touching = r.array<std::uint8_t>("pair touching", pairs);
  if (pl.row_start.size() != n + 1 || pl.r_star.size() != pairs || pl.m_star.size() != pairs ||
      pl.history.size() != pairs || pl.touching.size() != pairs ||
      static_cast<std::size_t>(pl.row_start.back()) != pairs)
    r.fail("pair list sizes disagree");
  for (ParticleIndex j : pl.partner)
    if (j < 0 || static_cast<std::size_t>(j) >= n) r.fail("a partner index out of range");
  pl.cross_slot.assign(pairs, 0);
  pl.build_columns(n);
  WallContactList wc;
  wc.row_start = r.array<std::int32_t>("wall-contact rows", n + 1);
  wc.wall = r.array<std::int32_t>("wall-contact walls", max_pairs);
  const std::size_t entries = wc.wall.size();
  wc.feature = r.array<std::int32_t>("wall-contact features", entries);
  wc.history = r.array<ContactHistory>("wall-contact histories", entries);
  wc.touching = r.array<std::uint8_t>("wall-contact touching", entries);
  if (wc.row_start.size() != n + 1 || wc.feature.size() != entries || wc.history.size() != entries ||
      wc.touching.size() != entries || static_cast<std::size_t>(wc.row_start.back()) != entries)
    r.fail("wall-contact list sizes disagree");
  for (std::int32_t w : wc.wall)
    if (w < 0 || static_cast<std::size_t>(w) >= s.walls.size()) r.fail("a wall index out of range");
  wc.force_on_wall.assign(entries, Vec3::Zero());
  wc.contact_point.assign(entries, Vec3::Zero());
  wc.couple_on_wall.assign(entries, Vec3::Zero());
  const auto wall_position = r.array<Vec3>("wall build positions", s.walls.size());
  const auto wall_orientation = r.array<Quat>("wall build orientations", s.walls.size());
  if (wall_position.size() != s.walls.size() || wall_orientation.size() != s.walls.size())
    r.fail("its walls are not the state's");
  if (!r.at_end()) r.fail("bytes after the end");
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    s.walls[w].position_at_build = wall_position[w];
    s.walls[w].orientation_at_build = wall_orientation[w];
  }
  s.pairs = std::move(pl);
  s.wall_contacts = std::move(wc);
  search.restore(std::move(at_build), stats);
}

}  // namespace rollsim::dem::io
