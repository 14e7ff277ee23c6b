#pragma once
// A CSV file held as text cells with their positions, so that every complaint about a cell can name
// file, line and column. Numbers are converted on request, not on reading: design files may carry
// text columns (point type) next to numeric ones.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace rollsim::support {

struct CsvCell {
  std::string text;
  int line = 0;    // 1-based line in the source
  int column = 0;  // 1-based character column where the cell starts
};

class CsvTable {
 public:
  std::string source;                       // file name used in messages
  std::vector<std::string> header;
  std::vector<std::vector<CsvCell>> rows;   // every row has header.size() cells

  std::size_t row_count() const { return rows.size(); }
  // Index of a header column, or -1 when the table has no such column.
  int find_column(std::string_view name) const;
  // Index of a header column; throws InputError naming the file and the columns it does have.
  std::size_t column(std::string_view name) const;
  // The cell as a finite number; throws InputError "file:line:column: ..." otherwise.
  double number(std::size_t row, std::size_t column) const;
  std::vector<double> numbers(std::size_t column) const;
  // "file:line:column" of a cell, for messages.
  std::string where(std::size_t row, std::size_t column) const;
};

// RFC 4180 style: comma separated, double-quoted cells may hold commas and doubled quotes. Blank lines
// and lines starting with '#' are skipped (they let a design file carry a comment).
CsvTable parse_csv(std::string_view text, std::string source);
CsvTable read_csv(const std::filesystem::path& path);

// Quotes a cell only when it needs it.
std::string csv_escape(std::string_view cell);
// The text of a CSV file.
std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
// Writes the whole file under a temporary name and renames it into place, so a reader (or a resumed
// sweep) never sees half a table.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);

// Shortest text that reads back as the same double ("0.1", "2500000", "1e-07").
std::string format_number(double value);
// A row of numbers as cells, each by format_number (a flag 0 or 1 is written "0" or "1").
std::vector<std::string> number_cells(std::initializer_list<double> values);

}  // namespace rollsim::support
