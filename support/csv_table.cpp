#include "support/csv_table.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>

#include "support/atomic_file.h"
#include "support/input_error.h"

namespace rollsim::support {

int CsvTable::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::size_t CsvTable::column(std::string_view name) const {
  const int index = find_column(name);
  if (index < 0) {
    throw InputError(fmt::format("{}:1: no column '{}' (columns: {})", source, name, fmt::join(header, ", ")));
  }
  return static_cast<std::size_t>(index);
}

std::string CsvTable::where(std::size_t row, std::size_t col) const {
  const CsvCell& cell = rows.at(row).at(col);
  return fmt::format("{}:{}:{}", source, cell.line, cell.column);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& text = rows.at(row).at(col).text;
  // strtod rather than from_chars: it accepts a leading '+', which spreadsheets write.
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  const bool whole = end != begin && std::string_view(end).find_first_not_of(" \t") == std::string_view::npos;
  // ERANGE with a finite result is an underflow (a subnormal, as format_number writes the smallest doubles): a
  // number; with an infinite one it is an overflow ("1e999"): not
  if (text.empty() || !whole || !std::isfinite(value)) {
    throw InputError(fmt::format("{}: column '{}': '{}' is not a finite number", where(row, col), header.at(col),
                                 text));
  }
  return value;
}

std::vector<double> CsvTable::numbers(std::size_t col) const {
  std::vector<double> values(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) values[r] = number(r, col);
  return values;
}

namespace {

// Splits one logical record starting at text[pos]; advances pos past its line end. Quoted cells may
// span lines, so the line counter advances inside too.
std::vector<CsvCell> split_record(std::string_view text, std::size_t& pos, int& line, const std::string& source) {
  std::vector<CsvCell> cells;
  std::size_t line_start = pos;
  while (true) {
    CsvCell cell;
    cell.line = line;
    cell.column = static_cast<int>(pos - line_start) + 1;
    if (pos < text.size() && text[pos] == '"') {
      ++pos;
      while (true) {
        if (pos >= text.size()) {
          throw InputError(fmt::format("{}:{}:{}: unterminated quoted cell", source, cell.line, cell.column));
        }
        const char c = text[pos++];
        if (c == '"') {
          if (pos < text.size() && text[pos] == '"') {
            cell.text += '"';
            ++pos;
          } else {
            break;
          }
        } else {
          if (c == '\n') {
            ++line;
            line_start = pos;
          }
          cell.text += c;
        }
      }
      // Only spaces may follow a closing quote before the separator.
      while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
    } else {
      while (pos < text.size() && text[pos] != ',' && text[pos] != '\n' && text[pos] != '\r') {
        cell.text += text[pos++];
      }
      // Trim surrounding blanks: "0.3, 0.05" is common in hand-written files.
      const auto first = cell.text.find_first_not_of(" \t");
      const auto last = cell.text.find_last_not_of(" \t");
      cell.text = first == std::string::npos ? std::string{} : cell.text.substr(first, last - first + 1);
    }
    cells.push_back(std::move(cell));
    if (pos < text.size() && text[pos] == ',') {
      ++pos;
      continue;
    }
    if (pos < text.size() && text[pos] == '\r') ++pos;
    if (pos < text.size() && text[pos] == '\n') ++pos;
    ++line;
    return cells;
  }
}

bool skippable_line(std::string_view text, std::size_t pos) {
  std::size_t end = text.find('\n', pos);
  if (end == std::string_view::npos) end = text.size();
  const std::string_view line = text.substr(pos, end - pos);
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

void skip_line(std::string_view text, std::size_t& pos, int& line) {
  const std::size_t end = text.find('\n', pos);
  pos = end == std::string_view::npos ? text.size() : end + 1;
  ++line;
}

}  // namespace

CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable table;
  table.source = std::move(source);
  std::size_t pos = 0;
  int line = 1;
  bool have_header = false;
  while (pos < text.size()) {
    if (skippable_line(text, pos)) {
      skip_line(text, pos, line);
      continue;
    }
    std::vector<CsvCell> cells = split_record(text, pos, line, table.source);
    if (!have_header) {
      for (auto& cell : cells) {
        if (cell.text.empty()) {
          throw InputError(fmt::format("{}:{}:{}: empty column name", table.source, cell.line, cell.column));
        }
        if (table.find_column(cell.text) >= 0) {
          throw InputError(
              fmt::format("{}:{}:{}: column '{}' appears twice", table.source, cell.line, cell.column, cell.text));
        }
        table.header.push_back(cell.text);
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw InputError(fmt::format("{}:{}: {} cells where the header has {}", table.source, cells.front().line,
                                   cells.size(), table.header.size()));
    }
    table.rows.push_back(std::move(cells));
  }
  if (!have_header) throw InputError(fmt::format("{}: no header line", table.source));
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) { return parse_csv(read_text_file(path), path.string()); }

std::string csv_escape(std::string_view cell) {
  if (cell.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(cell);
  std::string quoted = "\"";
  for (const char c : cell) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string text;
  auto append_row = [&text](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) text += ',';
      text += csv_escape(cells[i]);
    }
    text += '\n';
  };
  append_row(header);
  for (const auto& row : rows) append_row(row);
  return text;
}

void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  write_file_atomically(path, csv_text(header, rows));
}

std::string format_number(double value) {
  // fmt's default for double is the shortest round-trip form.
  return fmt::format("{}", value);
}

std::vector<std::string> number_cells(std::initializer_list<double> values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (const double v : values) cells.push_back(format_number(v));
  return cells;
}

}  // namespace rollsim::support
