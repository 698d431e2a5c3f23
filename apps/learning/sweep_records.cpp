#include "sweep_records.hpp"

#include "file_io.hpp"
#include "sweep_report.hpp"
#include "task_record.hpp"
#include "text_values.hpp"
#include "learning_errors.hpp"

#include <brio/error.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

namespace brio::learning {
namespace {

// the first line of a records file of format k
std::string format_line(int k) { return "# brio sweep records " + std::to_string(k); }

// a whole number of a records field, or nullopt
template <class Int>
std::optional<Int> whole(const std::string& text) {
  Int v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

std::string exact(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string encode_curve(const std::vector<CurvePoint>& curve) {
  std::string out;
  for (const CurvePoint& p : curve) {
    if (!out.empty()) out += ';';
    out += std::to_string(p.trial) + ":" + std::to_string(p.starts) + ":" + std::to_string(p.hole_plays) + ":" +
           exact(p.hole_mean_steps) + ":" + std::to_string(p.success_plays) + ":" + exact(p.success_mean_steps) + ":" +
           std::to_string(p.other_plays) + ":" + exact(p.other_mean_steps);
  }
  return out;
}

// where a records file is being read, for messages
struct Place {
  const std::filesystem::path& path;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("", path.string() + ":" + std::to_string(line) + ": " + what);
  }
};

std::vector<CurvePoint> decode_curve(const std::string& text, const Place& at) {
  std::vector<CurvePoint> curve;
  if (text.empty()) return curve;
  for (const std::string& point : app::split(text, ';')) {
    const std::vector<std::string> f = app::split(point, ':');
    if (f.size() != 8) at.fail("field 'curve': expected 8 ':'-separated numbers per point, got '" + point + "'");
    CurvePoint p;
    const auto trial = whole<long long>(f[0]);
    const auto starts = whole<int>(f[1]), holes = whole<int>(f[2]), successes = whole<int>(f[4]),
               others = whole<int>(f[6]);
    const auto hole_steps = app::parse_finite(f[3]), success_steps = app::parse_finite(f[5]),
               other_steps = app::parse_finite(f[7]);
    if (!trial || !starts || !holes || !successes || !others || !hole_steps || !success_steps || !other_steps ||
        *trial < 0 || *starts < 0 || *holes < 0 || *successes < 0 || *others < 0 ||
        *holes + *successes + *others != *starts) {
      at.fail("field 'curve': bad point '" + point + "'");
    }
    p.trial = *trial;
    p.starts = *starts;
    p.hole_plays = *holes;
    p.hole_mean_steps = *hole_steps;
    p.success_plays = *successes;
    p.success_mean_steps = *success_steps;
    p.other_plays = *others;
    p.other_mean_steps = *other_steps;
    curve.push_back(p);
  }
  return curve;
}

void require_plan_fields(const nlohmann::json& plan, const Place& at) {
  const auto need = [&](const char* key, bool ok) {
    if (!plan.contains(key) || !ok) at.fail(std::string("plan: field '") + key + "' missing or of the wrong type");
  };
  need("param", plan.contains("param") && plan["param"].is_string());
  need("values", plan.contains("values") && plan["values"].is_array() && !plan["values"].empty());
  if (plan.contains("values")) {
    for (const auto& v : plan["values"]) {
      if (!v.is_string()) at.fail("plan: field 'values' must hold strings");
    }
  }
  need("runs", plan.contains("runs") && plan["runs"].is_number_unsigned() && plan["runs"].get<int>() >= 1);
  need("seed", plan.contains("seed") && plan["seed"].is_number_unsigned());
  need("trials",
       plan.contains("trials") && plan["trials"].is_number_unsigned() && plan["trials"].get<long long>() >= 1);
  need("measure", plan.contains("measure") && plan["measure"].is_string());
  need("curves", plan.contains("curves") && plan["curves"].is_boolean());
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::vector<std::string> parts = app::split(text, '/');
  const auto k = parts.size() == 2 ? whole<int>(parts[0]) : std::nullopt;
  const auto n = parts.size() == 2 ? whole<int>(parts[1]) : std::nullopt;
  if (!k || !n || *n < 1 || *n > 100000 || *k < 1 || *k > *n) {
    throw InputError("shard", "expected K/N with 1 <= K <= N <= 100000 (shard K of N), got '" + text + "'");
  }
  return {*k, *n};
}

std::string file_hash(const std::filesystem::path& path) {
  return fnv1a64_hex(app::read_text_file(path, std::size_t{1} << 26));
}

std::string plan_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key)) return key + ": " + value.dump() + " against none";
    if (b.at(key) != value) return key + ": " + value.dump() + " against " + b.at(key).dump();
  }
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) return key + ": none against " + value.dump();
  }
  return {};
}

std::string records_header(const SweepIdentity& id, const Shard& shard) {
  return format_line(records_format) + "\n# plan " + id.plan.dump() + "\n# shard " + std::to_string(shard.index) + "/" +
         std::to_string(shard.count) + "\n" + records_columns(id, records_format) + "\n";
}

std::string records_columns(const SweepIdentity& id, int format) {
  return sweep_runs_columns(id.stable(), format >= 2) + (id.curves() ? ",curve" : "") + (format >= 3 ? ",check" : "");
}

std::string record_check(const SweepIdentity& id, std::string_view row) {
  return fnv1a64_hex("# plan " + id.plan.dump() + "\n" + std::string(row));
}

std::string record_row(const SweepIdentity& id, const SweepCell& cell) {
  const std::string row =
      sweep_run_row(id.param(), cell, id.stable(), true) + (id.curves() ? "," + encode_curve(cell.result.curve) : "");
  return row + "," + record_check(id, row) + "\n";
}

RecordedRun parse_record_row(const SweepIdentity& id, const std::string& checked_line,
                             const std::filesystem::path& path, int line_no, int format) {
  const Place place{path, line_no};
  std::string line = checked_line;
  if (format >= 3) {
    // the last field is the row's check: FNV-1a 64 of the plan line and the row before it
    const auto comma = line.rfind(',');
    const std::string written = comma == std::string::npos ? std::string() : line.substr(comma + 1);
    if (comma == std::string::npos || written.size() != 16 ||
        written.find_first_not_of("0123456789abcdef") != std::string::npos) {
      place.fail("field 'check': expected 16 hex digits at the end of the row, got '" + written + "'");
    }
    line.resize(comma);
    const std::string actual = record_check(id, line);
    if (actual != written) {
      place.fail("field 'check': the row hashes to " + actual + ", not " + written +
                 ": it was changed after it was written (or belongs to another sweep's plan)");
    }
  }
  const std::vector<std::string> f = app::split(line, ',');
  const bool diverged_columns = format >= 2;
  const std::size_t expected = 9 + (diverged_columns ? 2 : 0) + (id.stable() ? 1 : 0) + (id.curves() ? 1 : 0);
  if (f.size() != expected) {
    place.fail("expected " + std::to_string(expected) + " fields, got " + std::to_string(f.size()));
  }
  if (f[0] != id.param()) place.fail("field 'param': '" + f[0] + "' is not the plan's " + id.param());
  const std::vector<std::string> values = id.values();
  const auto value = std::find(values.begin(), values.end(), f[1]);
  if (value == values.end()) place.fail("field 'value': '" + f[1] + "' is not one of the plan's values");
  const auto run = whole<int>(f[2]);
  if (!run || *run < 0 || *run >= id.runs()) {
    place.fail("field 'run': expected 0 to " + std::to_string(id.runs() - 1) + ", got '" + f[2] + "'");
  }
  const auto seed = whole<std::uint64_t>(f[3]);
  if (!seed || *seed != id.seed() + static_cast<std::uint64_t>(*run)) {
    place.fail("field 'seed': run " + f[2] + " has seed " +
               std::to_string(id.seed() + static_cast<std::uint64_t>(*run)) + ", got '" + f[3] + "'");
  }
  RecordedRun r;
  r.cell = static_cast<std::size_t>(value - values.begin()) * static_cast<std::size_t>(id.runs()) +
           static_cast<std::size_t>(*run);
  r.line = line_no;
  r.result.value = f[1];
  r.result.run = *run;
  r.result.seed = *seed;
  const long long cap = id.trials();
  // a learnt trial: empty (never) or 1 to the cap
  const auto learnt = [&](std::size_t i, const char* name) -> long long {
    if (f[i].empty()) return -1;
    const auto t = whole<long long>(f[i]);
    if (!t || *t < 1 || *t > cap) {
      place.fail(std::string("field '") + name + "': expected empty or 1 to " + std::to_string(cap) + ", got '" + f[i] +
                 "'");
    }
    return *t;
  };
  const auto count = [&](std::size_t i, const char* name) -> long long {
    const auto t = whole<long long>(f[i]);
    if (!t || *t < 0) place.fail(std::string("field '") + name + "': expected a whole number >= 0, got '" + f[i] + "'");
    return *t;
  };
  r.result.result.first_full_trial = learnt(4, "first_full_trial");
  r.result.result.greedy_learned = learnt(5, "greedy_learned_trial");
  r.result.result.trials = count(6, "trials");
  if (r.result.result.trials < 1 || r.result.result.trials > cap) {
    place.fail("field 'trials': expected 1 to " + std::to_string(cap) + ", got '" + f[6] + "'");
  }
  r.result.result.actions = count(7, "actions");
  r.result.result.physics_steps = count(8, "physics_steps");
  if (id.stable()) r.result.result.stable_learned = learnt(9, "stable_learned_trial");
  // a diverged run: the trial it diverged in (its trials) and the updates by then; both empty otherwise
  const std::size_t d = id.stable() ? 10 : 9;
  if (diverged_columns && f[d].empty() != f[d + 1].empty()) {
    place.fail("fields 'diverged_trial' and 'diverged_updates': both or neither, got '" + f[d] + "' and '" + f[d + 1] +
               "'");
  }
  if (diverged_columns && !f[d].empty()) {
    r.result.result.diverged_trial = learnt(d, "diverged_trial");
    r.result.result.diverged_updates = count(d + 1, "diverged_updates");
    if (r.result.result.diverged_trial != r.result.result.trials) {
      place.fail("field 'diverged_trial': a diverged run ends in the trial it diverged in (" + f[6] + "), got '" +
                 f[d] + "'");
    }
  }
  if (id.curves()) r.result.result.curve = decode_curve(f.back(), place);
  return r;
}

RecordsFile read_records(const std::filesystem::path& path, bool torn_tail_allowed) {
  const std::string text = app::read_text_file(path, std::size_t{1} << 30);
  RecordsFile file;
  std::size_t at = 0;
  int line_no = 0;
  std::map<std::size_t, int> seen;
  std::string columns;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    ++line_no;
    const Place place{path, line_no};
    if (end == std::string::npos) {
      if (torn_tail_allowed && line_no > 4) break;  // a row cut short by a killed writer
      place.fail("the last line has no newline: the file is cut short (a killed shard, or a copy not finished)");
    }
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line_no == 1) {
      if (line == format_line(1) || line == format_line(2)) {
        file.format = line == format_line(1) ? 1 : 2;
      } else if (line != format_line(records_format)) {
        place.fail("not a brio sweep records file (expected '" + format_line(records_format) + "')");
      }
    } else if (line_no == 2) {
      if (line.rfind("# plan ", 0) != 0) place.fail("expected '# plan {...}'");
      try {
        file.id.plan = nlohmann::json::parse(line.substr(7));
      } catch (const nlohmann::json::exception&) {
        place.fail("plan: not valid JSON");
      }
      if (!file.id.plan.is_object()) place.fail("plan: expected a JSON object");
      require_plan_fields(file.id.plan, place);
      const auto values = file.id.values();
      for (std::size_t i = 0; i < values.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (values[j] == values[i]) place.fail("plan: value '" + values[i] + "' appears twice");
        }
      }
    } else if (line_no == 3) {
      if (line.rfind("# shard ", 0) != 0) place.fail("expected '# shard K/N'");
      try {
        file.shard = parse_shard(line.substr(8));
      } catch (const InputError& e) {
        place.fail(e.what());
      }
    } else if (line_no == 4) {
      columns = records_columns(file.id, file.format);
      if (line != columns) place.fail("expected the columns '" + columns + "'");
    } else {
      RecordedRun r = parse_record_row(file.id, line, path, line_no, file.format);
      const std::string& f1 = r.result.value;
      const std::string f2 = std::to_string(r.result.run);
      if (!file.shard.holds(r.cell)) {
        place.fail("run " + f2 + " of " + f1 + " does not belong to shard " + std::to_string(file.shard.index) + "/" +
                   std::to_string(file.shard.count));
      }
      if (const auto [it, fresh] = seen.emplace(r.cell, line_no); !fresh) {
        place.fail("run " + f2 + " of " + f1 + " is already on line " + std::to_string(it->second));
      }
      file.runs.push_back(std::move(r));
    }
    file.complete_bytes = at;
  }
  if (line_no < 4) Place{path, line_no}.fail("the header is incomplete (4 lines expected)");
  return file;
}

void start_journal(const std::filesystem::path& path, const SweepIdentity& id, const Shard& shard, bool exists,
                   std::size_t complete_bytes, int format) {
  if (!exists) {
    write_file_atomically(path, records_header(id, shard));
    return;
  }
  if (format < records_format) {
    const RecordsFile old = read_records(path, true);
    std::string text = records_header(id, shard);
    for (const RecordedRun& r : old.runs) text += record_row(id, r.result);
    write_file_atomically(path, text);
    return;
  }
  std::error_code ec;
  std::filesystem::resize_file(path, complete_bytes, ec);
  if (ec) throw brio::Error("journal " + path.string() + ": cannot cut off its torn last row: " + ec.message());
}

}  // namespace brio::learning
