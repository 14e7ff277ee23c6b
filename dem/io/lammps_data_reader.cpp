#include "dem/io/lammps_data_reader.h"

#include <cerrno>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>

namespace rollsim::dem::io {

namespace {

struct Line {
  std::size_t number = 0;      // 1-based line number in the file
  std::string_view content;    // text before any '#', trimmed
  std::string_view comment;    // text after the first '#', trimmed
};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t number = 1;
  for (;;) {
    const auto end = text.find('\n');
    std::string_view raw = text.substr(0, end);
    Line line;
    line.number = number++;
    const auto hash = raw.find('#');
    line.content = trim(raw.substr(0, hash));
    if (hash != std::string_view::npos) line.comment = trim(raw.substr(hash + 1));
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

std::string join(const std::vector<std::string_view>& words, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < words.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += words[i];
  }
  return out;
}

// Header lines start with a number; section keywords ("Atoms", "Pair Coeffs") with a letter.
bool starts_with_number(std::string_view s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

class Parser {
 public:
  explicit Parser(std::filesystem::path source) : source_(std::move(source)) {}

  LammpsSphereData parse(std::string_view text);

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& reason) const { throw InputError(source_, line, reason); }

  double number(std::string_view token, std::size_t line, const char* what) const {
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);  // from_chars takes no '+'
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value) || digits.empty())
      fail(line, std::string("bad number '") + std::string(token) + "' for " + what);
    return value;
  }

  long long integer(std::string_view token, std::size_t line, const char* what) const {
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
      fail(line, std::string("bad integer '") + std::string(token) + "' for " + what);
    return value;
  }

  void header_line(const Line& line);
  std::size_t atoms_section(const std::vector<Line>& lines, std::size_t first, const Line& keyword);
  std::size_t velocities_section(const std::vector<Line>& lines, std::size_t first, const Line& keyword);
  // Lines of a section: from `first` up to the next line that does not start with a number.
  std::size_t section_end(const std::vector<Line>& lines, std::size_t first) const;

  std::filesystem::path source_;
  LammpsSphereData data_;
  std::optional<long long> atom_count_;
  std::size_t atom_count_line_ = 0;
  std::optional<long long> type_count_;
  std::array<bool, 3> have_bounds_{false, false, false};
  bool seen_atoms_ = false;
  bool seen_velocities_ = false;
  std::unordered_map<ParticleId, std::size_t> index_of_id_;
  std::vector<std::size_t> atom_line_;  // file line of each atom, for duplicate-id messages
};

void Parser::header_line(const Line& line) {
  const auto words = split_words(line.content);
  const auto keyword_is = [&](std::size_t numbers, std::initializer_list<std::string_view> keyword) {
    if (words.size() != numbers + keyword.size()) return false;
    std::size_t i = numbers;
    for (auto k : keyword)
      if (words[i++] != k) return false;
    return true;
  };
  if (keyword_is(1, {"atoms"})) {
    if (atom_count_) fail(line.number, "'atoms' count given twice");
    atom_count_ = integer(words[0], line.number, "the atom count");
    if (*atom_count_ < 0) fail(line.number, "negative atom count");
    atom_count_line_ = line.number;
    return;
  }
  if (keyword_is(1, {"atom", "types"})) {
    if (type_count_) fail(line.number, "'atom types' count given twice");
    type_count_ = integer(words[0], line.number, "the atom type count");
    if (*type_count_ < 1) fail(line.number, "the atom type count must be at least 1");
    return;
  }
  static constexpr std::array<std::array<std::string_view, 2>, 3> bounds{{{"xlo", "xhi"}, {"ylo", "yhi"}, {"zlo", "zhi"}}};
  for (int axis = 0; axis < 3; ++axis) {
    if (!keyword_is(2, {bounds[axis][0], bounds[axis][1]})) continue;
    if (have_bounds_[axis]) fail(line.number, std::string("'") + join(words, 2) + "' given twice");
    const double lo = number(words[0], line.number, "a box bound");
    const double hi = number(words[1], line.number, "a box bound");
    if (!(lo < hi)) fail(line.number, std::string("empty box: ") + std::string(bounds[axis][0]) + " must be below " + std::string(bounds[axis][1]));
    data_.box_lo_m[axis] = lo;
    data_.box_hi_m[axis] = hi;
    have_bounds_[axis] = true;
    return;
  }
  if (keyword_is(3, {"xy", "xz", "yz"})) fail(line.number, "triclinic boxes (xy xz yz) are not supported");
  // Topology and other styles' counts: harmless when zero, which is what write_data puts there.
  static const std::vector<std::vector<std::string_view>> zero_only{
      {"bonds"}, {"angles"}, {"dihedrals"}, {"impropers"}, {"bond", "types"}, {"angle", "types"},
      {"dihedral", "types"}, {"improper", "types"}, {"extra", "bond", "per", "atom"},
      {"extra", "angle", "per", "atom"}, {"extra", "dihedral", "per", "atom"},
      {"extra", "improper", "per", "atom"}, {"extra", "special", "per", "atom"}, {"ellipsoids"}, {"lines"},
      {"triangles"}, {"bodies"}};
  for (const auto& keyword : zero_only) {
    if (words.size() != 1 + keyword.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < keyword.size(); ++i) match = match && words[1 + i] == keyword[i];
    if (!match) continue;
    if (integer(words[0], line.number, "a count") != 0)
      fail(line.number, "'" + join(words, 1) + "' must be 0: atom_style sphere has no such data");
    return;
  }
  fail(line.number, "unknown header line '" + std::string(line.content) + "'");
}

std::size_t Parser::section_end(const std::vector<Line>& lines, std::size_t first) const {
  std::size_t i = first;
  while (i < lines.size() && (lines[i].content.empty() || starts_with_number(lines[i].content))) ++i;
  return i;
}

std::size_t Parser::atoms_section(const std::vector<Line>& lines, std::size_t first, const Line& keyword) {
  if (seen_atoms_) fail(keyword.number, "second Atoms section");
  seen_atoms_ = true;
  if (!keyword.comment.empty()) {
    const auto style = split_words(keyword.comment);
    if (!style.empty() && style[0] != "sphere")
      fail(keyword.number, "Atoms section is of atom style '" + std::string(style[0]) + "', expected 'sphere'");
  }
  if (!atom_count_) fail(keyword.number, "Atoms section before an 'N atoms' header line");
  if (!type_count_) fail(keyword.number, "Atoms section before an 'N atom types' header line");
  for (int axis = 0; axis < 3; ++axis)
    if (!have_bounds_[axis]) fail(keyword.number, "Atoms section before the box bounds (xlo xhi, ylo yhi, zlo zhi)");

  const std::size_t end = section_end(lines, first);
  const auto n = static_cast<std::size_t>(*atom_count_);
  data_.id.reserve(n);
  data_.type.reserve(n);
  data_.diameter_m.reserve(n);
  data_.density_kg_m3.reserve(n);
  data_.position_m.reserve(n);
  data_.image.reserve(n);
  index_of_id_.reserve(n);
  for (std::size_t i = first; i < end; ++i) {
    const Line& line = lines[i];
    if (line.content.empty()) continue;
    const auto words = split_words(line.content);
    if (words.size() != 7 && words.size() != 10)
      fail(line.number, "expected 7 columns 'id type diameter density x y z' (or 10 with image flags), got " +
                            std::to_string(words.size()));
    const long long id = integer(words[0], line.number, "the atom id");
    if (id <= 0) fail(line.number, "atom id must be positive, got " + std::to_string(id));
    const long long type = integer(words[1], line.number, "the atom type");
    if (type < 1 || type > *type_count_)
      fail(line.number, "atom type " + std::to_string(type) + " outside 1.." + std::to_string(*type_count_));
    const double diameter = number(words[2], line.number, "the diameter");
    if (!(diameter > 0.0)) fail(line.number, "diameter must be > 0, got " + std::string(words[2]));
    const double density = number(words[3], line.number, "the density");
    if (!(density > 0.0)) fail(line.number, "density must be > 0, got " + std::string(words[3]));
    Vec3 position;
    for (int axis = 0; axis < 3; ++axis) position[axis] = number(words[4 + axis], line.number, "a coordinate");
    for (int axis = 0; axis < 3; ++axis)
      if (position[axis] < data_.box_lo_m[axis] || position[axis] > data_.box_hi_m[axis])
        fail(line.number, "atom " + std::to_string(id) + " lies outside the box along " + "xyz"[axis]);
    std::array<int, 3> image{0, 0, 0};
    if (words.size() == 10)
      for (int axis = 0; axis < 3; ++axis)
        image[axis] = static_cast<int>(integer(words[7 + axis], line.number, "an image flag"));

    const auto [it, inserted] = index_of_id_.emplace(id, data_.id.size());
    if (!inserted)
      fail(line.number, "duplicate atom id " + std::to_string(id) + " (first on line " +
                            std::to_string(atom_line_[it->second]) + ")");
    atom_line_.push_back(line.number);
    data_.id.push_back(id);
    data_.type.push_back(static_cast<int>(type));
    data_.diameter_m.push_back(diameter);
    data_.density_kg_m3.push_back(density);
    data_.position_m.push_back(position);
    data_.image.push_back(image);
  }
  if (data_.id.size() != n)
    fail(keyword.number, "Atoms section has " + std::to_string(data_.id.size()) + " lines but line " +
                             std::to_string(atom_count_line_) + " says " + std::to_string(n) + " atoms");
  return end;
}

std::size_t Parser::velocities_section(const std::vector<Line>& lines, std::size_t first, const Line& keyword) {
  if (seen_velocities_) fail(keyword.number, "second Velocities section");
  if (!seen_atoms_) fail(keyword.number, "Velocities section before the Atoms section");
  seen_velocities_ = true;
  const std::size_t end = section_end(lines, first);
  data_.velocity_m_s.assign(data_.size(), Vec3::Zero());
  data_.angular_velocity_rad_s.assign(data_.size(), Vec3::Zero());
  std::vector<bool> seen(data_.size(), false);
  std::size_t count = 0;
  for (std::size_t i = first; i < end; ++i) {
    const Line& line = lines[i];
    if (line.content.empty()) continue;
    const auto words = split_words(line.content);
    if (words.size() != 7)
      fail(line.number, "expected 7 columns 'id vx vy vz wx wy wz', got " + std::to_string(words.size()));
    const long long id = integer(words[0], line.number, "the atom id");
    const auto it = index_of_id_.find(id);
    if (it == index_of_id_.end()) fail(line.number, "velocity for unknown atom id " + std::to_string(id));
    if (seen[it->second]) fail(line.number, "duplicate velocity for atom id " + std::to_string(id));
    seen[it->second] = true;
    for (int axis = 0; axis < 3; ++axis) {
      data_.velocity_m_s[it->second][axis] = number(words[1 + axis], line.number, "a velocity");
      data_.angular_velocity_rad_s[it->second][axis] = number(words[4 + axis], line.number, "an angular velocity");
    }
    ++count;
  }
  if (count != data_.size())
    fail(keyword.number, "Velocities section has " + std::to_string(count) + " lines for " +
                             std::to_string(data_.size()) + " atoms");
  return end;
}

LammpsSphereData Parser::parse(std::string_view text) {
  const auto lines = split_lines(text);
  std::size_t i = 1;  // line 1 is the title
  for (; i < lines.size(); ++i) {
    if (lines[i].content.empty()) continue;
    if (!starts_with_number(lines[i].content)) break;
    header_line(lines[i]);
  }
  while (i < lines.size()) {
    const Line& keyword = lines[i];
    if (keyword.content.empty()) {
      ++i;
      continue;
    }
    if (keyword.content == "Atoms") {
      i = atoms_section(lines, i + 1, keyword);
    } else if (keyword.content == "Velocities") {
      i = velocities_section(lines, i + 1, keyword);
    } else {
      fail(keyword.number, "unknown section '" + std::string(keyword.content) +
                               "' (an atom_style sphere file has only Atoms and Velocities)");
    }
  }
  if (!atom_count_) fail(0, "no 'N atoms' header line");
  if (!seen_atoms_ && *atom_count_ > 0) fail(0, "no Atoms section");
  if (!seen_atoms_) {
    for (int axis = 0; axis < 3; ++axis)
      if (!have_bounds_[axis]) fail(0, "no box bounds (xlo xhi, ylo yhi, zlo zhi)");
    data_.atom_type_count = static_cast<int>(type_count_.value_or(0));
  } else {
    data_.atom_type_count = static_cast<int>(*type_count_);
  }
  if (!seen_velocities_) {
    data_.velocity_m_s.assign(data_.size(), Vec3::Zero());
    data_.angular_velocity_rad_s.assign(data_.size(), Vec3::Zero());
  }
  return std::move(data_);
}

}  // namespace

LammpsSphereData parse_lammps_sphere_data(std::string_view text, const std::filesystem::path& source_name) {
  return Parser(source_name).parse(text);
}

LammpsSphereData read_lammps_sphere_data(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(file, 0, "read failed");
  return parse_lammps_sphere_data(buffer.str(), file);
}

}  // namespace rollsim::dem::io
