// Output columns defined once, as a name and an accessor, and the writers that lay a list of them
// out as CSV, as JSON objects and as a markdown table.
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "format.hpp"

namespace energy_drift {

/// What a cell holds: nothing (an empty CSV cell), text, a number, a count or a yes/no.
using Value = std::variant<std::monostate, std::string, double, std::size_t, bool>;

/// Which outputs show a column.
enum Output : unsigned {
  kCsv = 1,
  kJson = 2,
  kMarkdown = 4,
  kEveryOutput = kCsv | kJson | kMarkdown
};

/// A markdown cell: text with its '|' escaped, numbers as Sci(x, 4) ("none" when not finite),
/// yes or a bold NO (a failure must stand out).
inline std::string MarkdownCell(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::string>) {
          std::string text = v;
          for (std::size_t at = text.find('|'); at != std::string::npos;
               at = text.find('|', at + 2))
            text.replace(at, 1, "\\|");
          return text;
        } else if constexpr (std::is_same_v<V, double>) {
          return std::isfinite(v) ? Sci(v, 4) : "none";
        } else if constexpr (std::is_same_v<V, std::size_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<V, bool>) {
          return v ? "yes" : "**NO**";
        } else {
          return "";
        }
      },
      value);
}

/// One column of an output: its name (CSV header, JSON key) and how to read it from a row.
template <typename Row>
struct Field {
  std::string name;
  std::function<Value(const Row&)> get;
  unsigned outputs = kEveryOutput;                   ///< Output bits of the files that show it.
  std::string heading = {};                          ///< Markdown heading; empty: the name.
  std::string (*cell)(const Value&) = MarkdownCell;  ///< How markdown shows it.
};

template <typename Row>
using Fields = std::vector<Field<Row>>;

/// The columns of a part of a row under their own names, read through `part`, a pointer to the
/// part or nullptr when the row has none (then the cells are empty).
template <typename Row, typename Part, typename GetPart>
Fields<Row> Through(GetPart part, const Fields<Part>& fields) {
  Fields<Row> out;
  for (const Field<Part>& f : fields) {
    const auto get = [part, partGet = f.get](const Row& row) {
      const Part* p = part(row);
      return p ? partGet(*p) : Value();
    };
    out.push_back({f.name, get, f.outputs, f.heading, f.cell});
  }
  return out;
}

template <typename Row>
Fields<Row> Join(Fields<Row> first, const Fields<Row>& second) {
  first.insert(first.end(), second.begin(), second.end());
  return first;
}

// ---- CSV ---------------------------------------------------------------------------------------

/// A CSV cell: numbers as the stream's precision gives them, yes/no as 1/0.
inline void WriteCsvCell(std::ostream& out, const Value& value) {
  std::visit(
      [&out](const auto& v) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) out << v;
      },
      value);
}

/// A CSV file written row by row.
template <typename Row>
class CsvWriter {
 public:
  /// Writes the header; numbers get `precision` significant digits.
  CsvWriter(const std::filesystem::path& path, Fields<Row> fields, int precision)
      : out_(path), fields_(std::move(fields)) {
    const char* separator = "";
    for (const Field<Row>& f : fields_) {
      if (!(f.outputs & kCsv)) continue;
      out_ << separator << f.name;
      separator = ",";
    }
    out_ << '\n' << std::setprecision(precision);
  }
  void Write(const Row& row) {
    const char* separator = "";
    for (const Field<Row>& f : fields_) {
      if (!(f.outputs & kCsv)) continue;
      out_ << separator;
      WriteCsvCell(out_, f.get(row));
      separator = ",";
    }
    out_ << '\n';
  }

 private:
  std::ofstream out_;
  Fields<Row> fields_;
};

template <typename Row>
void WriteCsv(const std::filesystem::path& path, const std::vector<Row>& rows,
              const Fields<Row>& fields, int precision) {
  CsvWriter<Row> writer(path, fields, precision);
  for (const Row& row : rows) writer.Write(row);
}

// ---- JSON --------------------------------------------------------------------------------------

/// A JSON value: text quoted, numbers with 10 digits (null when not finite), yes/no as true/false.
inline std::string JsonValue(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        std::ostringstream s;
        if constexpr (std::is_same_v<V, std::string>) {
          s << '"';
          for (char c : v) s << (c == '"' || c == '\\' ? "\\" : "") << c;
          s << '"';
        } else if constexpr (std::is_same_v<V, double>) {
          if (!std::isfinite(v)) return "null";
          s << std::setprecision(10) << v;
        } else if constexpr (std::is_same_v<V, bool>) {
          s << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<V, std::size_t>) {
          s << v;
        } else {
          s << "null";
        }
        return s.str();
      },
      value);
}

/// "name": value
template <typename Row>
std::string JsonMember(const Field<Row>& field, const Row& row) {
  return "\"" + field.name + "\": " + JsonValue(field.get(row));
}

/// {"a": 1, "b": 2}: the JSON columns of one row.
template <typename Row>
void WriteJsonObject(std::ostream& out, const Row& row, const Fields<Row>& fields) {
  const char* separator = "";
  out << '{';
  for (const Field<Row>& f : fields) {
    if (!(f.outputs & kJson)) continue;
    out << separator << JsonMember(f, row);
    separator = ", ";
  }
  out << '}';
}

/// "key": [ one object a line ], indented as a member of the top-level object.
template <typename Row>
void WriteJsonArray(std::ostream& out, const std::string& key, const std::vector<Row>& rows,
                    const Fields<Row>& fields) {
  out << "  \"" << key << "\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out << "    ";
    WriteJsonObject(out, rows[i], fields);
    out << (i + 1 < rows.size() ? "," : "") << '\n';
  }
  out << "  ]";
}

// ---- Markdown ----------------------------------------------------------------------------------

/// A markdown table of the rows' markdown columns.
template <typename Row>
void WriteMarkdownTable(std::ostream& out, const std::vector<Row>& rows,
                        const Fields<Row>& fields) {
  std::string rule = "|";
  out << '|';
  for (const Field<Row>& f : fields) {
    if (!(f.outputs & kMarkdown)) continue;
    out << ' ' << (f.heading.empty() ? f.name : f.heading) << " |";
    rule += "---|";
  }
  out << '\n' << rule << '\n';
  for (const Row& row : rows) {
    out << '|';
    for (const Field<Row>& f : fields)
      if (f.outputs & kMarkdown) out << ' ' << f.cell(f.get(row)) << " |";
    out << '\n';
  }
}

}  // namespace energy_drift
