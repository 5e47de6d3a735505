// The scene file's "toon" object: each key checked with its path, as the rest of the file.
#include "engine/io/scene_toon.h"

#include <vector>

#include "engine/core/check.h"
#include "engine/io/toon_lookup_file.h"

namespace celvk {
namespace {

std::filesystem::path resolved(const std::filesystem::path& baseFolder, const std::string& file) {
  const std::filesystem::path path(file);
  return path.is_relative() ? baseFolder / path : path;
}

// The file as a ToonLookupSource keeps it: absolute, so that a writer can make it relative
// to wherever the scene is saved. Without a current folder it stays as given.
std::filesystem::path absoluteSource(const std::filesystem::path& file) {
  std::error_code error;
  const std::filesystem::path path = std::filesystem::absolute(file, error);
  return error ? file : path.lexically_normal();
}

// A lookup image file; its own one-line error becomes the key's problem. Its absolute path
// goes to `source`.
ToonLookup readLookupImage(const JsonReader& reader, const Json& value, const std::string& path,
                           const std::filesystem::path& baseFolder, bool ramp,
                           ToonLookupSource& source) {
  if (!value.is_string() || value.get<std::string>().empty())
    reader.fail(path, "expected an image file name");
  try {
    const std::filesystem::path file = resolved(baseFolder, value.get<std::string>());
    ToonLookup lookup = ramp ? readRampFile(file) : readXToonFile(file);
    source = ToonLookupSource{.image = absoluteSource(file)};
    return lookup;
  } catch (const Error& error) {
    reader.fail(path, error.what());
  }
}

// "ramp": an image file, colour stops [{"at": 0.0, "color": [r, g, b]}, ...], or true for
// the built-in ramp (an empty lookup), which a saved scene needs to say "on" without a
// source; false leaves the ramp off.
ToonLookup readRamp(const JsonReader& reader, const Json& value, const std::string& path,
                    const std::filesystem::path& baseFolder, ToonLookupSource& source) {
  source = ToonLookupSource{};
  if (value.is_boolean()) return ToonLookup{};
  if (value.is_string()) return readLookupImage(reader, value, path, baseFolder, true, source);
  if (!value.is_array() || value.empty())
    reader.fail(path,
                "expected an image file name or an array of colour stops "
                "[{\"at\": 0..1, \"color\": [r, g, b]}, ...], or true (the built-in ramp)");
  std::vector<ColorStop> stops;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = element(path, i);
    reader.checkKeys(value[i], at, {"at", "color"});
    if (!value[i].contains("at") || !value[i].contains("color"))
      reader.fail(at, "a colour stop needs \"at\" and \"color\"");
    const float position = reader.readNumber(value[i]["at"], child(at, "at"), 0.0f, 1.0f);
    if (!stops.empty() && !(position > stops.back().at))
      reader.fail(child(at, "at"), "must be greater than the previous stop's " +
                                       JsonReader::formatted(stops.back().at) +
                                       " (stops are sorted by at)");
    constexpr float kAnyFactor = 1e6f;  // factors > 1 brighten; the ramp texture is float
    stops.push_back(
        {position, reader.readColor(value[i]["color"], child(at, "color"), kAnyFactor)});
  }
  source.stops = stops;
  return rampFromStops(stops);
}

// "shade": {"color": [r, g, b], "override": false, "enabled": true}; the object turns it on.
void readShade(const JsonReader& reader, const Json& value, const std::string& path,
               ToonShade& shade) {
  reader.checkKeys(value, path, {"enabled", "color", "override"});
  shade.enabled = true;
  if (value.contains("enabled"))
    shade.enabled = reader.readBool(value["enabled"], child(path, "enabled"));
  if (value.contains("color"))
    shade.color = reader.readColor(value["color"], child(path, "color"), 1.0f);
  if (value.contains("override"))
    shade.override = reader.readBool(value["override"], child(path, "override"));
}

// "xtoon": {"image": FILE, "axis": "depth" | "n-dot-v", "near": N, "far": F, "power": R,
// "enabled": true}; the object turns it on; without "image", the built-in map.
void readXToon(const JsonReader& reader, const Json& value, const std::string& path,
               const std::filesystem::path& baseFolder, XToon& xtoon, Scene& scene,
               ToonLookupSource& source) {
  reader.checkKeys(value, path, {"enabled", "image", "axis", "near", "far", "power"});
  xtoon.enabled = true;
  if (value.contains("enabled"))
    xtoon.enabled = reader.readBool(value["enabled"], child(path, "enabled"));
  if (value.contains("image"))
    scene.xtoonMap =
        readLookupImage(reader, value["image"], child(path, "image"), baseFolder, false, source);
  if (value.contains("axis")) {
    const Json& axis = value["axis"];
    const std::optional<XToonAxis> known =
        axis.is_string() ? findXToonAxis(axis.get<std::string>()) : std::nullopt;
    if (!known) reader.fail(child(path, "axis"), "expected \"depth\" or \"n-dot-v\"");
    xtoon.axis = *known;
  }
  if (value.contains("near") != value.contains("far"))
    reader.fail(child(path, value.contains("near") ? "far" : "near"),
                "missing: near and far come together (neither: the camera's planes)");
  if (value.contains("near")) {
    xtoon.nearDistance = reader.readNumber(value["near"], child(path, "near"), 1e-6f, 1e9f);
    xtoon.farDistance = reader.readNumber(value["far"], child(path, "far"), 1e-6f, 1e9f);
    if (!(xtoon.farDistance > xtoon.nearDistance))
      reader.fail(child(path, "far"),
                  "must be greater than near (" + JsonReader::formatted(xtoon.nearDistance) + ")");
  }
  if (value.contains("power"))
    xtoon.power = reader.readNumber(value["power"], child(path, "power"), 0.0f, 1e3f);
}

}  // namespace

ToonSettings readToonSettings(const JsonReader& reader, const Json& value, const std::string& path,
                              const std::filesystem::path& baseFolder, Scene& scene,
                              ToonLookupSource& rampSource, ToonLookupSource& xtoonSource) {
  reader.checkKeys(
      value, path,
      {"band_antialiasing", "specular", "rim", "debug_view", "shade", "ramp", "xtoon", "mtoon"});
  ToonSettings toon;
  if (value.contains("debug_view")) {
    const Json& view = value["debug_view"];
    const std::string at = child(path, "debug_view");
    if (!view.is_string()) reader.fail(at, "expected a string (" + debugViewList() + ")");
    const std::optional<DebugView> found = findDebugView(view.get<std::string>());
    if (!found)
      reader.fail(
          at, "unknown view '" + view.get<std::string>() + "' (expected " + debugViewList() + ")");
    toon.debugView = *found;
  }
  if (value.contains("band_antialiasing"))
    toon.bandAntialiasing =
        reader.readBool(value["band_antialiasing"], child(path, "band_antialiasing"));
  // A "specular" or "rim" object turns it on unless it says "enabled": false.
  if (value.contains("specular")) {
    const Json& specular = value["specular"];
    const std::string at = child(path, "specular");
    reader.checkKeys(specular, at, {"enabled", "size", "softness", "color"});
    toon.specular.enabled = true;
    if (specular.contains("enabled"))
      toon.specular.enabled = reader.readBool(specular["enabled"], child(at, "enabled"));
    if (specular.contains("size"))
      toon.specular.sizeDegrees =
          reader.readNumber(specular["size"], child(at, "size"), 0.0f, 90.0f);
    if (specular.contains("softness"))
      toon.specular.softnessDegrees =
          reader.readNumber(specular["softness"], child(at, "softness"), 0.0f, 90.0f);
    if (specular.contains("color"))
      toon.specular.color = reader.readColor(specular["color"], child(at, "color"), 1.0f);
  }
  if (value.contains("rim")) {
    const Json& rim = value["rim"];
    const std::string at = child(path, "rim");
    reader.checkKeys(rim, at, {"enabled", "width", "color"});
    toon.rim.enabled = true;
    if (rim.contains("enabled"))
      toon.rim.enabled = reader.readBool(rim["enabled"], child(at, "enabled"));
    if (rim.contains("width"))
      toon.rim.width = reader.readNumber(rim["width"], child(at, "width"), 0.0f, 1.0f);
    if (rim.contains("color"))
      toon.rim.color = reader.readColor(rim["color"], child(at, "color"), 1.0f);
  }
  if (value.contains("shade")) readShade(reader, value["shade"], child(path, "shade"), toon.shade);
  if (value.contains("ramp")) {
    scene.toonRamp = readRamp(reader, value["ramp"], child(path, "ramp"), baseFolder, rampSource);
    toon.ramp = !value["ramp"].is_boolean() || value["ramp"].get<bool>();
  }
  if (value.contains("xtoon"))
    readXToon(reader, value["xtoon"], child(path, "xtoon"), baseFolder, toon.xtoon, scene,
              xtoonSource);
  // ToonSettings::mtoon: the MToon shading of the materials that carry MToon data.
  if (value.contains("mtoon")) toon.mtoon = reader.readBool(value["mtoon"], child(path, "mtoon"));
  return toon;
}

}  // namespace celvk
