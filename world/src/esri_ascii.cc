// ESRI ASCII grid reader and writer.
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dem_checks.h"
#include "swarmsim/core/output_file.h"
#include "swarmsim/core/text.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::world {

namespace {

// Appends `format` filled in with `args` (std::snprintf rules) to `text`, however long.
template <typename... Args>
void AppendFormatted(std::string& text, const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return;
  const std::size_t at = text.size();
  text.resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(text.data() + at, static_cast<std::size_t>(n) + 1, format, args...);
  text.resize(at + static_cast<std::size_t>(n));
}

constexpr const char* kAllowedKeys =
    "ncols, nrows, xllcorner, xllcenter, yllcorner, yllcenter, cellsize, NODATA_value";

// The whitespace-separated tokens of `line`.
std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i == line.size()) return out;
    const std::size_t begin = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back(line.substr(begin, i - begin));
  }
}

// The number `token` spells entirely (decimal, optional sign and exponent), if any.
std::optional<double> ParseNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc::result_out_of_range && end == token.data() + token.size())
    return std::strtod(std::string(token).c_str(), nullptr);  // +-HUGE_VAL, or an underflow
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

// The header as read; a key's line is 0 while it is absent.
struct Header {
  enum Key { kNcols, kNrows, kX, kY, kCellsize, kNodata, kCount };
  std::array<double, kCount> value{};
  std::array<int, kCount> line{};
  bool x_corner = false, y_corner = false;  // xllcorner / yllcorner rather than ...center
};

std::optional<Header::Key> KeyOf(const std::string& key, Header& h) {
  if (key == "ncols") return Header::kNcols;
  if (key == "nrows") return Header::kNrows;
  if (key == "xllcorner" || key == "xllcenter") {
    h.x_corner = key == "xllcorner";
    return Header::kX;
  }
  if (key == "yllcorner" || key == "yllcenter") {
    h.y_corner = key == "yllcorner";
    return Header::kY;
  }
  if (key == "cellsize") return Header::kCellsize;
  if (key == "nodata_value") return Header::kNodata;
  return std::nullopt;
}

}  // namespace

DemGrid LoadEsriAsciiGrid(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open DEM");
  auto fail = [&](int line, const std::string& what) { dem_checks::Fail(path, line, what); };
  int line_no = 0;
  std::string line;
  std::vector<std::string_view> tokens;
  Header h;
  constexpr std::array<const char*, Header::kCount> kNames{"ncols",     "nrows",    "xllcorner",
                                                           "yllcorner", "cellsize", "NODATA_value"};
  // Header lines start with a letter; the first line that does not is data.
  bool have_data_line = false;
  while (std::getline(in, line)) {
    ++line_no;
    tokens = Tokens(line);
    if (tokens.empty()) continue;
    if (!std::isalpha(static_cast<unsigned char>(tokens[0][0]))) {
      have_data_line = true;
      break;
    }
    std::string key(tokens[0]);
    for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::optional<Header::Key> k = KeyOf(key, h);
    if (!k)
      fail(line_no, "(header): unknown key '" + Excerpt(tokens[0]) + "', allowed: " + kAllowedKeys);
    const std::string name(tokens[0]);
    if (h.line[*k] != 0)
      fail(line_no, name + ": given twice (line " + std::to_string(h.line[*k]) + " and here)");
    if (tokens.size() != 2)
      fail(line_no, name + (tokens.size() < 2 ? ": expected a number"
                                              : ": expected one number, found more"));
    const std::optional<double> v = ParseNumber(tokens[1]);
    if (!v || !std::isfinite(*v))
      fail(line_no, name + ": expected a number, got '" + Excerpt(tokens[1]) + "'");
    if (*k == Header::kNcols || *k == Header::kNrows) {
      if (!(*v == std::floor(*v) && *v >= 2))
        fail(line_no, name + ": " + Excerpt(tokens[1]) + " is not a whole number >= 2");
      if (*v > static_cast<double>(kMaxDemSamples))
        fail(line_no, name + ": " + Excerpt(tokens[1]) + " samples, more than the maximum " +
                          std::to_string(kMaxDemSamples));
    }
    h.value[*k] = *v;
    h.line[*k] = line_no;
  }
  const int first_data_line = have_data_line ? line_no : line_no + 1;
  for (int k = 0; k < Header::kNodata; ++k)
    if (h.line[k] == 0)
      fail(first_data_line, std::string(kNames[k]) +
                                ": missing; the header needs ncols, nrows, xllcorner or "
                                "xllcenter, yllcorner or yllcenter, cellsize");
  dem_checks::CheckSampleCount(path, h.line[Header::kNcols], "ncols, nrows",
                               static_cast<std::int64_t>(h.value[Header::kNcols]),
                               static_cast<std::int64_t>(h.value[Header::kNrows]));
  DemGrid g;
  g.ncols = static_cast<int>(h.value[Header::kNcols]);
  g.nrows = static_cast<int>(h.value[Header::kNrows]);
  g.cell_size_m = h.value[Header::kCellsize];
  // Samples sit at cell centres: a corner is half a cell south-west of the first sample.
  g.xll_m = h.value[Header::kX] + (h.x_corner ? 0.5 * g.cell_size_m : 0.0);
  g.yll_m = h.value[Header::kY] + (h.y_corner ? 0.5 * g.cell_size_m : 0.0);
  dem_checks::CheckPlacement(path, h.line[Header::kCellsize], "cellsize", g);
  const double nodata = h.line[Header::kNodata] != 0 ? h.value[Header::kNodata] : -9999.0;

  const std::size_t expected = static_cast<std::size_t>(g.ncols) * g.nrows;
  g.heights_m.reserve(expected);
  auto sample_key = [&] {
    const std::size_t k = g.heights_m.size();
    return "row " + std::to_string(k / g.ncols + 1) + ", column " + std::to_string(k % g.ncols + 1);
  };
  bool more = have_data_line;
  while (more) {
    for (std::string_view t : tokens) {
      if (g.heights_m.size() == expected)
        fail(line_no, "heights: expected " + std::to_string(expected) + " samples, found more");
      const std::optional<double> v = ParseNumber(t);
      if (!v) fail(line_no, sample_key() + ": expected a number, got '" + Excerpt(t) + "'");
      if (*v == nodata) {
        g.heights_m.push_back(std::nan(""));
        continue;
      }
      const std::string problem = dem_checks::HeightProblem(*v);
      if (!problem.empty()) fail(line_no, sample_key() + ": " + problem);
      g.heights_m.push_back(*v);
    }
    more = static_cast<bool>(std::getline(in, line));
    if (more) {
      ++line_no;
      tokens = Tokens(line);
    }
  }
  if (g.heights_m.size() != expected)
    fail(line_no, "heights: expected " + std::to_string(expected) + " samples, found " +
                      std::to_string(g.heights_m.size()));
  dem_checks::FillNodata(path, line_no, g);
  return g;
}

void WriteEsriAsciiGrid(const DemGrid& g, const std::string& path, int decimals) {
  std::string text =
      "ncols " + std::to_string(g.ncols) + "\nnrows " + std::to_string(g.nrows) + "\n";
  AppendFormatted(text, "xllcenter %.6f\nyllcenter %.6f\ncellsize %.6f\n", g.xll_m, g.yll_m,
                  g.cell_size_m);
  text += "NODATA_value -9999\n";
  for (int r = 0; r < g.nrows; ++r) {
    for (int c = 0; c < g.ncols; ++c)
      AppendFormatted(text, c == 0 ? "%.*f" : " %.*f", decimals,
                      g.heights_m[static_cast<std::size_t>(r) * g.ncols + c]);
    text += '\n';
  }
  WriteOutputFile(path, text);
}

}  // namespace swarmsim::world
