#include "src/record/viewer_page.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "src/core/files.h"
#include "src/core/json_text.h"
#include "src/core/palette.h"

namespace swarmsense {

namespace {

const char kTemplate[] = "src/record/viewer_template.html";
const char kDataMarker[] = "<!--SWARMSENSE-DATA-->";          // before the page's script
const char kNetworksMarker[] = "<!--SWARMSENSE-NETWORKS-->";  // after it

// Standard base64 (RFC 4648) of `bytes`.
std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t a = static_cast<unsigned char>(bytes[i]);
    const uint32_t b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const uint32_t c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const uint32_t triple = (a << 16) | (b << 8) | c;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

// zlib's deflate of `bytes` (what the browser's DecompressionStream("deflate") reads).
std::string Deflate(const std::string& bytes) {
  uLongf size = compressBound(bytes.size());
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(bytes.data()), bytes.size(), 6) != Z_OK)
    throw std::runtime_error("view: zlib could not compress the page's data");
  out.resize(size);
  return out;
}

// The little-endian bytes of `values` as float32, int32 or float64 (x86-64 is little-endian),
// byte-shuffled (all first bytes, then all second bytes, ...: as HDF5's shuffle filter does), so
// that deflate finds the slowly changing high bytes together.
template <typename T>
std::string ShuffledBytes(const std::vector<double>& values) {
  const size_t n = values.size();
  std::string out(n * sizeof(T), '\0');
  for (size_t i = 0; i < n; ++i) {
    const T v = static_cast<T>(values[i]);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (size_t b = 0; b < sizeof(T); ++b) out[b * n + i] = static_cast<char>(bytes[b]);
  }
  return out;
}

// `values` of shape (rows, columns) transposed to (columns, rows): one entity's whole trial
// together, which deflates better than one step's entities.
std::vector<double> Transposed(const std::vector<double>& values, size_t rows, size_t columns) {
  std::vector<double> out(values.size());
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < columns; ++c) out[c * rows + r] = values[r * columns + c];
  return out;
}

// The page's data elements: one <script type="application/octet-stream"> per array, its
// bytes shuffled, deflated and base64-encoded; a (rows, columns) array with columns > 1 is
// stored transposed (data-rows, data-columns), and the page transposes it back.
class DataBlocks {
 public:
  // Adds `values` as `id` (element id "d-<id>"), stored as T, of shape (rows, columns) when given.
  template <typename T>
  void Add(const std::string& id, const std::vector<double>& values, const char* type,
           size_t columns = 1) {
    const bool transpose = columns > 1 && values.size() % columns == 0;
    const size_t rows = transpose ? values.size() / columns : values.size();
    html_ << "<script type=\"application/octet-stream\" id=\"d-" << id << "\" data-type=\"" << type
          << "\"";
    if (transpose) html_ << " data-rows=\"" << rows << "\" data-columns=\"" << columns << "\"";
    html_ << ">"
          << Base64(
                 Deflate(ShuffledBytes<T>(transpose ? Transposed(values, rows, columns) : values)))
          << "</script>\n";
  }
  // Adds the array at `path` of `recording` when it exists, as float32 (or int32 if integer).
  void Add(const TrialRecording& recording, const std::string& path, const std::string& id) {
    const RecordedArray* a = recording.Find(path);
    if (!a) return;
    const size_t columns = a->shape.empty() ? 1 : static_cast<size_t>(a->shape[0]);
    if (a->integer)
      Add<int32_t>(id, a->values, "i32", columns);
    else
      Add<float>(id, a->values, "f32", columns);
  }
  std::string html() const { return html_.str(); }

 private:
  std::ostringstream html_;
};

// Per-step offsets of a table: entry rows of step s are [offsets[s], offsets[s + 1]).
std::vector<double> Offsets(const RecordedArray& step, int steps) {
  std::vector<double> offsets(steps + 1, 0);
  size_t row = 0;
  for (int s = 0; s < steps; ++s) {
    offsets[s] = static_cast<double>(row);
    while (row < step.values.size() && step.values[row] <= s) ++row;
  }
  offsets[steps] = static_cast<double>(row);
  return offsets;
}

// Each robot's (steps, inputs + outputs + hidden) block.
std::vector<double> NetworkBlock(const TrialRecording& recording, int robot) {
  const RecordedArray* parts[] = {recording.Find("robots/inputs"), recording.Find("robots/outputs"),
                                  recording.Find("robots/hidden")};
  std::vector<double> block;
  for (int s = 0; s < recording.steps(); ++s)
    for (const RecordedArray* a : parts) {
      const int width = a->shape[1];
      const size_t first = (static_cast<size_t>(s) * a->shape[0] + robot) * width;
      block.insert(block.end(), a->values.begin() + first, a->values.begin() + first + width);
    }
  return block;
}

// The palette (src/core/palette.h) as JSON: {"robot":"#f28c1a",...}, CSS hex colours.
std::string PaletteJson() {
  std::string out = "{";
  for (const NamedRgb& c : kPalette) {
    char hex[8];
    auto byte = [](float v) { return static_cast<int>(std::lround(255.0 * v)); };  // in double
    std::snprintf(hex, sizeof(hex), "#%02x%02x%02x", byte(c.rgb.r), byte(c.rgb.g), byte(c.rgb.b));
    out += std::string(out.size() > 1 ? "," : "") + Json(c.name) + ":" + Json(hex);
  }
  return out + "}";
}

}  // namespace

std::string ViewerPage(const TrialRecording& recording, const std::string& title) {
  const std::string page =
      ReadFileOrThrow(ResolveDataPath(kTemplate), "the viewer's page template", 1 << 20);
  const size_t marker = page.find(kDataMarker), networks_marker = page.find(kNetworksMarker);
  if (marker == std::string::npos || networks_marker == std::string::npos ||
      networks_marker < marker)
    throw std::runtime_error(std::string(kTemplate) + " lacks " + kDataMarker + " or " +
                             kNetworksMarker + " after it");
  const TrialStateLayout& layout = recording.layout();
  const int steps = recording.steps();
  // binary arrays: per-step entities, then the tables with their per-step offsets
  DataBlocks data;
  for (const char* name :
       {"x", "y", "heading", "sensor_range", "sensor_opening", "carrying", "posted"})
    data.Add(recording, std::string("robots/") + name, std::string("robots-") + name);
  for (const char* name : {"x", "y", "state"})
    data.Add(recording, std::string("preys/") + name, std::string("preys-") + name);
  for (const char* name : {"x", "y", "heading", "waypoint_x", "waypoint_y"})
    data.Add(recording, std::string("intruder/") + name, std::string("intruder-") + name);
  const std::vector<std::pair<std::string, std::vector<std::string>>> tables = {
      {"messages", {"sender", "receiver"}},
      {"estimates", {"robot", "x", "y"}},
      {"memories", {"robot", "cluster", "units", "x", "y", "time"}},
      {"clusters", {"id", "units", "x", "y"}},
      {"wall_sensors", {"x", "y", "direction", "range", "opening"}},
      {"detections", {"x", "y", "level"}}};
  for (const auto& [table, columns] : tables) {
    const RecordedArray* step = recording.Find(table + "/step");
    if (!step) continue;
    data.Add<int32_t>(table + "-offsets", Offsets(*step, steps), "i32");
    for (const std::string& c : columns) data.Add(recording, table + "/" + c, table + "-" + c);
  }
  // counters as float64, (steps, counters)
  std::vector<double> counters;
  for (int s = 0; s < steps; ++s)
    for (const std::string& name : layout.counter_names)
      counters.push_back(recording.Find("counters/" + name)->values[s]);
  data.Add<double>("counters", counters, "f64", layout.counter_names.size());
  const size_t width = layout.input_names.size() + layout.output_names.size() + layout.hidden;
  DataBlocks networks;
  for (int r = 0; r < recording.robots(); ++r)
    networks.Add<float>("net-" + std::to_string(r), NetworkBlock(recording, r), "f32", width);
  // names, sizes and constants as JSON
  std::ostringstream meta;
  meta << "{\"title\":" << Json(title) << ",\"steps\":" << steps
       << ",\"robots\":" << recording.robots() << ",\"preys\":" << recording.preys()
       << ",\"inputNames\":" << Json(layout.input_names)
       << ",\"outputNames\":" << Json(layout.output_names) << ",\"hidden\":" << layout.hidden
       << ",\"counterNames\":" << Json(layout.counter_names)
       << ",\"sectorDirections\":" << Json(layout.sector_directions)
       << ",\"sectorRange\":" << Json(layout.sector_range)
       << ",\"sectorOpening\":" << Json(layout.sector_opening) << ",\"palette\":" << PaletteJson()
       << ",\"attributes\":{\"seed\":" << Json(std::to_string(recording.seed()));
  for (const auto& [name, value] : recording.text_attributes())
    meta << "," << Json(name) << ":" << Json(value);
  for (const auto& [name, value] : recording.number_attributes())
    meta << "," << Json(name) << ":" << Json(value);
  for (const auto& [name, value] : recording.integer_attributes())
    meta << "," << Json(name) << ":" << value;
  meta << "}}";
  const size_t after = marker + std::strlen(kDataMarker);
  return page.substr(0, marker) + "<script type=\"application/json\" id=\"meta\">" + meta.str() +
         "</script>\n" + data.html() + page.substr(after, networks_marker - after) +
         networks.html() + page.substr(networks_marker + std::strlen(kNetworksMarker));
}

}  // namespace swarmsense
