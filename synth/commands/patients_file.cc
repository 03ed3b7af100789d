#include "synth/commands/patients_file.h"

#include <map>

#include "common/input_error.h"
#include "common/message_text.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "problems/gait/ankle_trajectory.h"
#include "synth/io/csv_table.h"
#include "synth/commands/linkage_command.h"

namespace synth {
namespace {

const char* const kExpected = "expected id and height_m, or id, thigh_m and shank_m";

// The header's columns: id and height_m, or id, thigh_m and shank_m.
bool measured_columns(const std::vector<std::string>& header, const std::string& origin) {
  const std::string at = origin + ": header";
  for (const std::string& c : header) {
    if (c != "id" && c != "height_m" && c != "thigh_m" && c != "shank_m") throw InputError(at, c, std::string("unknown column: ") + kExpected);
  }
  const auto has = [&header](const char* name) {
    for (const std::string& c : header) {
      if (c == name) return true;
    }
    return false;
  };
  if (!has("id")) throw InputError(at, "", std::string("missing column id: ") + kExpected);
  const bool height = has("height_m"), thigh = has("thigh_m"), shank = has("shank_m");
  if (height && (thigh || shank)) {
    throw InputError(at, thigh ? "thigh_m" : "shank_m", std::string("mixes height_m with measured legs: ") + kExpected);
  }
  if (!height && !thigh && !shank) throw InputError(at, "", std::string("missing column height_m: ") + kExpected);
  if (thigh != shank) throw InputError(at, "", std::string("missing column ") + (thigh ? "shank_m" : "thigh_m") + ": " + kExpected);
  return !height;
}

void check_id(const std::string& id, const std::string& where) {
  if (id.empty()) throw InputError(where, "", "must not be empty");
  if (id.size() > kMaxPatientIdBytes) {
    throw InputError(where, id.substr(0, 40) + "...", "at most " + std::to_string(kMaxPatientIdBytes) + " bytes");
  }
  for (unsigned char ch : id) {
    if (ch == '"') throw InputError(where, id, "must not hold quotes (cells are read as they stand, unquoted)");
    if (ch < 0x20 || ch == 0x7f) throw InputError(where, "byte " + std::to_string(ch), "control characters are not allowed in an id");
  }
  if (!is_utf8(id)) throw InputError(where, id, "is not UTF-8 text: save the file as UTF-8 (a spreadsheet's Latin-1 export?)");
}

double value(const std::string& cell, const std::string& where, double lo, double hi, const std::string& range) {
  const double v = parse_csv_number(cell, where);
  if (v < lo || v > hi) throw InputError(where, number_text(v), range);
  return v;
}

}  // namespace

std::vector<DesignCase> parse_patients_csv(const std::string& text, const std::string& origin) {
  const CsvCells t = parse_csv_cells(text, origin);
  const bool measured = measured_columns(t.header, origin);
  if (t.rows.size() > static_cast<size_t>(kMaxPatients)) {
    throw InputError(origin + ":" + std::to_string(t.lines[kMaxPatients]), "", "more than " + std::to_string(kMaxPatients) +
                                                                                  " patients: split the file");
  }
  std::vector<DesignCase> out;
  std::map<std::string, int> line_of;  // id -> its line
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string line = origin + ":" + std::to_string(t.lines[i]);
    DesignCase c{0, 0, 0, measured, "", line, line, line};
    for (size_t k = 0; k < t.header.size(); ++k) {
      const std::string& cell = t.rows[i][k];
      const std::string where = line + " column " + t.header[k];
      if (t.header[k] == "id") {
        check_id(cell, where);
        const auto [seen, fresh] = line_of.emplace(cell, t.lines[i]);
        if (!fresh) throw InputError(where, cell, "repeats the id of line " + std::to_string(seen->second) + ": each id once");
        c.id = cell;
      } else if (t.header[k] == "height_m") {
        c.height = value(cell, where, kMinHeightM, kMaxHeightM, height_range());
      } else if (t.header[k] == "thigh_m") {
        c.thigh = value(cell, where, kMinSegmentM, kMaxSegmentM, segment_range());
      } else {
        c.shank = value(cell, where, kMinSegmentM, kMaxSegmentM, segment_range());
      }
    }
    if (measured) {
      require_leg_of_a_patient({c.thigh, c.shank}, line + " columns thigh_m, shank_m");
      c.height = problems::height_from_leg({c.thigh, c.shank});
    } else {
      const geometry::LegLengths leg = problems::leg_from_height(c.height);
      c.thigh = leg.thigh;
      c.shank = leg.shank;
    }
    out.push_back(c);
  }
  return out;
}

std::vector<DesignCase> load_patients_file(const std::string& path, const std::string& option) {
  return parse_patients_csv(read_text_file(path, option), path);
}

}  // namespace synth
