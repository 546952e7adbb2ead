#include "csc3d/mission/Mission.h"

#include "Footprints.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/Units.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace csc3d
{
    namespace
    {
        /** The message as one line: line breaks quoted from the file are written as \n, \r. */
        std::string oneLine(const std::string &text)
        {
            std::string out;
            out.reserve(text.size());
            for (char c : text)
            {
                if (c == '\n')
                    out += "\\n";
                else if (c == '\r')
                    out += "\\r";
                else
                    out += c;
            }
            return out;
        }

        std::string location(const std::string &file, int line, int column)
        {
            std::ostringstream s;
            s << file;
            if (line > 0)
            {
                s << ':' << line;
                if (column > 0)
                    s << ':' << column;
            }
            return s.str();
        }

        /** Optimal string alignment distance (edits, with adjacent transpositions), case-blind. */
        int editDistance(const std::string &a0, const std::string &b0)
        {
            std::string a = a0, b = b0;
            std::transform(a.begin(), a.end(), a.begin(), [](unsigned char c) { return std::tolower(c); });
            std::transform(b.begin(), b.end(), b.begin(), [](unsigned char c) { return std::tolower(c); });
            const std::size_t n = a.size(), m = b.size();
            std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
            for (std::size_t i = 0; i <= n; ++i)
                d[i][0] = static_cast<int>(i);
            for (std::size_t j = 0; j <= m; ++j)
                d[0][j] = static_cast<int>(j);
            for (std::size_t i = 1; i <= n; ++i)
                for (std::size_t j = 1; j <= m; ++j)
                {
                    const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
                    d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
                    if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
                }
            return d[n][m];
        }

        /** True when \e text is well-formed UTF-8 (no overlong forms, surrogates or code points
            above U+10FFFF). */
        bool validUtf8(const std::string &text)
        {
            std::size_t i = 0;
            const std::size_t n = text.size();
            while (i < n)
            {
                const unsigned char c = static_cast<unsigned char>(text[i]);
                std::size_t extra = 0;
                unsigned long code = 0;
                if (c < 0x80)
                {
                    ++i;
                    continue;
                }
                if (c >= 0xC2 && c <= 0xDF)
                    extra = 1, code = c & 0x1Fu;
                else if (c >= 0xE0 && c <= 0xEF)
                    extra = 2, code = c & 0x0Fu;
                else if (c >= 0xF0 && c <= 0xF4)
                    extra = 3, code = c & 0x07u;
                else
                    return false;
                if (i + extra >= n)
                    return false;
                for (std::size_t k = 1; k <= extra; ++k)
                {
                    const unsigned char d = static_cast<unsigned char>(text[i + k]);
                    if ((d & 0xC0u) != 0x80u)
                        return false;
                    code = (code << 6) | (d & 0x3Fu);
                }
                if ((extra == 2 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) ||
                    (extra == 3 && (code < 0x10000 || code > 0x10FFFF)))
                    return false;
                i += extra + 1;
            }
            return true;
        }

        /** The known key closest to \e key, if it is close enough to be a misspelling. */
        std::string closest(const std::string &key, const std::vector<std::string> &known)
        {
            // Known keys are short words: a long key is no misspelling of one.
            constexpr std::size_t longestMisspelling = 64;
            if (key.size() > longestMisspelling)
                return {};
            std::string best;
            int bestDistance = 1 << 30;
            for (const std::string &k : known)
            {
                const int d = editDistance(key, k);
                if (d < bestDistance)
                {
                    bestDistance = d;
                    best = k;
                }
            }
            const int allowed = std::max(1, std::min(2, static_cast<int>(key.size()) / 3));
            return bestDistance <= allowed ? best : std::string();
        }

        std::string joined(const std::vector<std::string> &v)
        {
            std::string s;
            for (const std::string &k : v)
                s += (s.empty() ? "" : ", ") + k;
            return s;
        }

        class Parser
        {
        public:
            explicit Parser(std::string file) : file_(std::move(file)) {}

            [[noreturn]] void fail(const YAML::Node &at, const std::string &message) const
            {
                const YAML::Mark m = at.Mark();
                throw MissionError(file_, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1, message);
            }

            /** Checks that \e node is a map, with no duplicate keys and no keys outside \e known. */
            void checkMap(const YAML::Node &node, const std::string &context, const std::vector<std::string> &known,
                          bool allowUnknown = false) const
            {
                if (!node.IsMap())
                    fail(node, context + ": must be a map of keys (" + joined(known) + ")");
                std::set<std::string> seen;
                for (auto it = node.begin(); it != node.end(); ++it)
                {
                    if (!it->first.IsScalar())
                        fail(it->first, context + ": a key must be a plain name");
                    const std::string key = it->first.Scalar();
                    if (!seen.insert(key).second)
                        fail(it->first, context + ": duplicate key '" + key + "'");
                    if (std::find(known.begin(), known.end(), key) != known.end())
                        continue;
                    const std::string hint = closest(key, known);
                    if (allowUnknown && hint.empty())
                        continue;
                    fail(it->first, context + ": unknown key '" + key + "'" +
                                        (hint.empty() ? " (known keys: " + joined(known) + ")"
                                                      : " (did you mean '" + hint + "'?)"));
                }
            }

            YAML::Node require(const YAML::Node &map, const std::string &key, const std::string &context) const
            {
                const YAML::Node n = map[key];
                if (!n.IsDefined() || n.IsNull())
                    fail(map, context + ": missing field '" + key + "'");
                return n;
            }

            double number(const YAML::Node &n, const std::string &key, const std::string &context) const
            {
                const std::string what = context + ": field '" + key + "' must be a number";
                if (!n.IsScalar())
                    fail(n, what);
                double v = 0.0;
                try
                {
                    v = n.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    fail(n, what + ", got '" + n.Scalar() + "'");
                }
                if (!std::isfinite(v))
                    fail(n, what + " (finite), got '" + n.Scalar() + "'");
                return v;
            }

            double positive(const YAML::Node &n, const std::string &key, const std::string &context) const
            {
                const double v = number(n, key, context);
                if (!(v > 0.0))
                    fail(n, context + ": field '" + key + "' must be positive, got " + n.Scalar());
                return v;
            }

            double nonNegative(const YAML::Node &n, const std::string &key, const std::string &context) const
            {
                const double v = number(n, key, context);
                if (v < 0.0)
                    fail(n, context + ": field '" + key + "' must not be negative, got " + n.Scalar());
                return v;
            }

            template <int N>
            Eigen::Matrix<double, N, 1> vector(const YAML::Node &n, const std::string &key,
                                               const std::string &context, const char *shape) const
            {
                const std::string what =
                    context + ": field '" + key + "' must be a list of " + std::to_string(N) + " numbers " + shape;
                if (!n.IsSequence() || n.size() != static_cast<std::size_t>(N))
                    fail(n, what);
                Eigen::Matrix<double, N, 1> v;
                for (int i = 0; i < N; ++i)
                {
                    const YAML::Node e = n[static_cast<std::size_t>(i)];
                    if (!e.IsScalar())
                        fail(e, what);
                    try
                    {
                        v[i] = e.as<double>();
                    }
                    catch (const YAML::Exception &)
                    {
                        fail(e, what + ", got '" + e.Scalar() + "'");
                    }
                    if (!std::isfinite(v[i]))
                        fail(e, what + " (finite), got '" + e.Scalar() + "'");
                }
                return v;
            }

            std::string name(const YAML::Node &map, const std::string &context) const
            {
                const YAML::Node n = require(map, "name", context);
                if (!n.IsScalar() || n.Scalar().empty())
                    fail(n, context + ": field 'name' must be a non-empty name");
                if (n.Scalar().size() > MissionLimits::maxNameBytes)
                    fail(n, context + ": field 'name' is " + std::to_string(n.Scalar().size()) + " bytes long, at most " +
                                std::to_string(MissionLimits::maxNameBytes));
                if (!validUtf8(n.Scalar()))
                    fail(n, context + ": field 'name' is not UTF-8 text");
                return n.Scalar();
            }

            /** Records the name \e nm of the entry at \e nameNode in \e seen (name -> line);
                a name seen before fails, naming the line of both. */
            void once(std::map<std::string, int> &seen, const std::string &nm, const YAML::Node &nameNode,
                      const std::string &context, const char *what) const
            {
                const YAML::Mark m = nameNode.Mark();
                const int line = m.is_null() ? 0 : m.line + 1;
                const auto [it, inserted] = seen.emplace(nm, line);
                if (!inserted)
                    fail(nameNode, context + ": duplicate " + what + " name, also at line " + std::to_string(it->second));
            }

            /** Fails at the key \e key of \e map when \e count (of \e what) exceeds \e most. */
            void atMost(const YAML::Node &map, const std::string &key, std::size_t count, std::size_t most,
                        const std::string &context, const std::string &what) const
            {
                if (count > most)
                    fail(keyNode(map, key),
                         context + ": " + std::to_string(count) + " " + what + ", at most " + std::to_string(most));
            }

            /** "building 'tower-a'" when the entry has a usable name, else "building #3". */
            static std::string entryName(const YAML::Node &e, const std::string &kind, std::size_t index)
            {
                if (e.IsMap())
                {
                    const YAML::Node n = e["name"];
                    if (n.IsDefined() && n.IsScalar() && !n.Scalar().empty() &&
                        n.Scalar().size() <= MissionLimits::maxNameBytes && validUtf8(n.Scalar()))
                        return kind + " '" + n.Scalar() + "'";
                }
                return kind + " #" + std::to_string(index + 1);
            }

            /** The key node \e key of \e map (for its position), or the map itself. */
            static YAML::Node keyNode(const YAML::Node &map, const std::string &key)
            {
                if (map.IsMap())
                    for (auto it = map.begin(); it != map.end(); ++it)
                        if (it->first.IsScalar() && it->first.Scalar() == key)
                            return it->first;
                return map;
            }

            /** A sequence, or an empty list for a missing or null node. */
            std::vector<YAML::Node> list(const YAML::Node &n, const std::string &context) const
            {
                std::vector<YAML::Node> out;
                if (!n.IsDefined() || n.IsNull())
                    return out;
                if (!n.IsSequence())
                    fail(n, context + ": must be a list");
                for (std::size_t i = 0; i < n.size(); ++i)
                    out.push_back(n[i]);
                return out;
            }

            void vehicle(const YAML::Node &n, Mission &m) const
            {
                const std::string ctx = "vehicle";
                checkMap(n, ctx, {"airspeed", "load_factor", "gravity", "max_climb", "max_descent"});
                const double va = number(require(n, "airspeed", ctx), "airspeed", ctx);
                const double eta = number(require(n, "load_factor", ctx), "load_factor", ctx);
                // optional: gravity, and the steepest climb and descent in degrees (default: none)
                auto optional = [&](const char *key, double otherwise) {
                    const YAML::Node v = n[key];
                    return v.IsDefined() && !v.IsNull() ? number(v, key, ctx) : otherwise;
                };
                const double g = optional("gravity", 9.81), up = optional("max_climb", 90.0), down = optional("max_descent", 90.0);
                for (const auto &[key, value] : {std::pair<const char *, double>{"max_climb", up}, {"max_descent", down}})
                    if (!(value > 0.0 && value <= 90.0))
                        fail(n[key], ctx + ": field '" + key + "' must be in (0, 90] degrees, got " + n[key].Scalar());
                const PitchLimits pitch{degToRad(up), degToRad(down)};
                try
                {
                    m.vehicle = Vehicle(va, eta, g).withPitchLimits(pitch);
                }
                catch (const std::exception &e)
                {
                    fail(n, ctx + ": " + e.what());
                }
            }

            /** The optional steady wind and what the waypoints' directions mean in it. */
            void wind(const YAML::Node &root, Mission &m) const
            {
                const YAML::Node w = root["wind"];
                if (w.IsDefined() && !w.IsNull())
                {
                    m.wind = vector<3>(w, "wind", "mission", "[wx, wy, wz] in m/s");
                    try
                    {
                        checkWind(m.wind, m.vehicle.airspeed());
                    }
                    catch (const std::invalid_argument &e)
                    {
                        fail(w, std::string("wind: ") + e.what());
                    }
                }
                const YAML::Node d = root["directions"];
                if (d.IsDefined() && !d.IsNull())
                {
                    const std::string v = d.IsScalar() ? d.Scalar() : std::string();
                    try
                    {
                        m.directions = directionKindFromName(v);
                    }
                    catch (const std::invalid_argument &)
                    {
                        fail(d, "directions: must be 'course' (the ground course, the default) or 'heading' (the air "
                                "heading), got '" + v + "'");
                    }
                }
            }

            /** The optional geographic origin: the local frame is east-north-up at it. */
            void origin(const YAML::Node &root, Mission &m) const
            {
                const YAML::Node o = root["origin"];
                if (!o.IsDefined() || o.IsNull())
                    return;
                const std::string ctx = "origin";
                checkMap(o, ctx, {"lat", "lon", "alt", "altitude"});
                const YAML::Node datum = o["altitude"];
                if (datum.IsDefined() && !datum.IsNull() && !(datum.IsScalar() && datum.Scalar() == "ellipsoid"))
                    fail(datum, "origin: field 'altitude' must be 'ellipsoid' (heights above the WGS84 ellipsoid; "
                                "heights above the mean sea level need a geoid model, which csc3d does not take)");
                const GeoPoint g{number(require(o, "lat", ctx), "lat", ctx), number(require(o, "lon", ctx), "lon", ctx),
                                 number(require(o, "alt", ctx), "alt", ctx)};
                try
                {
                    m.frame = GeoFrame(g);
                }
                catch (const std::invalid_argument &e)
                {
                    fail(o, e.what());
                }
            }

            /** The local position of the geographic point \e n ([lat, lon, alt], or [lat, lon]
                at the origin's height when \e dims is 2) of entry \e c. */
            Eigen::Vector3d geoPosition(const YAML::Node &n, const Mission &m, const std::string &c, int dims) const
            {
                if (!m.frame)
                    fail(n, c + ": field 'geo' needs the mission's 'origin' (the local frame is east-north-up at it)");
                // [lat, lon] stands at the origin's height
                const Eigen::Vector3d v = dims == 3 ? vector<3>(n, "geo", c, "[lat, lon, alt]")
                                                    : vector<2>(n, "geo", c, "[lat, lon]").homogeneous();
                const GeoPoint g{v.x(), v.y(), dims == 3 ? v.z() : m.frame->origin().altitude};
                try
                {
                    return m.frame->toLocal(g);
                }
                catch (const std::invalid_argument &e)
                {
                    fail(n, c + ": " + e.what());
                }
            }

            /** The centre of a building or cylinder: 'center' in metres, or 'geo' with an origin. */
            Eigen::Vector2d centreOf(const YAML::Node &e, const Mission &m, const std::string &c) const
            {
                const YAML::Node g = e["geo"];
                if (g.IsDefined() && !g.IsNull())
                {
                    if (e["center"].IsDefined())
                        fail(g, c + ": give either 'center' or 'geo', not both");
                    return geoPosition(g, m, c, 2).head<2>();
                }
                return vector<2>(require(e, "center", c), "center", c, "[x, y]");
            }

            void world(const YAML::Node &n, Mission &m) const
            {
                const std::string ctx = "world";
                checkMap(n, ctx, {"bounds", "min_altitude", "safety_margin", "buildings", "cylinders", "footprints"});
                const YAML::Node b = n["bounds"];
                if (b.IsDefined() && !b.IsNull())
                {
                    const std::string bctx = "world bounds";
                    checkMap(b, bctx, {"min", "max"});
                    const Eigen::Vector3d lo = vector<3>(require(b, "min", bctx), "min", bctx, "[x, y, z]");
                    const Eigen::Vector3d hi = vector<3>(require(b, "max", bctx), "max", bctx, "[x, y, z]");
                    for (int k = 0; k < 3; ++k)
                        if (!(lo[k] < hi[k]))
                            fail(b, bctx + ": min must be below max on every axis (axis " + std::string(1, "xyz"[k]) +
                                        ")");
                    m.world.setBounds(lo, hi);
                }
                const YAML::Node alt = n["min_altitude"];
                if (alt.IsDefined() && !alt.IsNull())
                    m.world.setMinAltitude(nonNegative(alt, "min_altitude", ctx));
                const YAML::Node margin = n["safety_margin"];
                if (margin.IsDefined() && !margin.IsNull())
                    m.safetyMargin = nonNegative(margin, "safety_margin", ctx);

                const std::vector<YAML::Node> buildings = list(n["buildings"], "world buildings");
                const std::vector<YAML::Node> cylinders = list(n["cylinders"], "world cylinders");
                atMost(n, "buildings", buildings.size(), MissionLimits::maxObstacles, "world buildings", "obstacles");
                atMost(n, "cylinders", buildings.size() + cylinders.size(), MissionLimits::maxObstacles,
                       "world cylinders", "obstacles (buildings and cylinders together)");
                std::map<std::string, int> names;
                for (std::size_t i = 0; i < buildings.size(); ++i)
                {
                    const YAML::Node &e = buildings[i];
                    const std::string c = entryName(e, "building", i);
                    checkMap(e, c, {"name", "center", "geo", "side", "height"});
                    const std::string nm = name(e, c);
                    once(names, nm, e["name"], c, "obstacle");
                    const Eigen::Vector2d centre = centreOf(e, m, c);
                    const double side = positive(require(e, "side", c), "side", c);
                    const double height = positive(require(e, "height", c), "height", c);
                    try
                    {
                        m.world.addBuilding(nm, centre, side, height, m.safetyMargin);
                    }
                    catch (const std::invalid_argument &err)
                    {
                        fail(e, err.what());  // e.g. side / sqrt(2) + margin overflows
                    }
                }
                for (std::size_t i = 0; i < cylinders.size(); ++i)
                {
                    const YAML::Node &e = cylinders[i];
                    const std::string c = entryName(e, "cylinder", i);
                    checkMap(e, c, {"name", "center", "geo", "radius", "height"});
                    const std::string nm = name(e, c);
                    once(names, nm, e["name"], c, "obstacle");
                    const Eigen::Vector2d centre = centreOf(e, m, c);
                    const double radius = positive(require(e, "radius", c), "radius", c);
                    const double height = positive(require(e, "height", c), "height", c);
                    m.world.addCylinder(nm, centre, radius, height);
                }
                const std::vector<YAML::Node> footprints = list(n["footprints"], "world footprints");
                for (std::size_t i = 0; i < footprints.size(); ++i)
                    mission_detail::addFootprints(footprintSource(footprints[i], i), m.safetyMargin, m, names);
            }

            /** A 'footprints' entry (docs/autopilot.md section 3). */
            mission_detail::FootprintSource footprintSource(const YAML::Node &e, std::size_t i) const
            {
                const std::string c = "footprints #" + std::to_string(i + 1);
                checkMap(e, c, {"file", "coordinates", "height_property", "tolerance", "invalid"});
                mission_detail::FootprintSource s;
                const YAML::Node f = require(e, "file", c), h = e["height_property"], t = e["tolerance"];
                if (!f.IsScalar() || f.Scalar().empty())
                    fail(f, c + ": field 'file' must name a GeoJSON file");
                s.file = f.Scalar();
                const std::filesystem::path dir = std::filesystem::path(file_).parent_path();
                s.path = std::filesystem::path(s.file).is_absolute() ? s.file : (dir / s.file).string();
                auto word = [&](const char *key, std::initializer_list<const char *> allowed) -> std::string {
                    const YAML::Node w = e[key];
                    for (const char *a : allowed)
                        if (!w.IsDefined() || w.IsNull() || (w.IsScalar() && w.Scalar() == a))
                            return w.IsDefined() && !w.IsNull() ? a : *allowed.begin();
                    fail(w, c + ": field '" + key + "' must be " + joined({allowed.begin(), allowed.end()}));
                };
                s.wgs84 = word("coordinates", {"wgs84", "local"}) == "wgs84";
                s.skipInvalid = word("invalid", {"refuse", "skip"}) == "skip";
                s.heightProperty = h.IsDefined() && h.IsScalar() ? h.Scalar() : s.heightProperty;
                s.tolerance = t.IsDefined() && !t.IsNull() ? positive(t, "tolerance", c) : s.tolerance;
                return s;
            }

            void waypoints(const YAML::Node &root, Mission &m) const
            {
                const YAML::Node n = require(root, "waypoints", "mission");
                const std::vector<YAML::Node> items = list(n, "waypoints");
                if (items.size() < 2)
                    fail(keyNode(root, "waypoints"),
                         "waypoints: a mission needs at least two waypoints, got " + std::to_string(items.size()));
                atMost(root, "waypoints", items.size(), MissionLimits::maxWaypoints, "waypoints", "waypoints");
                std::map<std::string, int> names;
                for (std::size_t i = 0; i < items.size(); ++i)
                {
                    const YAML::Node &e = items[i];
                    const std::string c = entryName(e, "waypoint", i);
                    checkMap(e, c, {"name", "position", "geo", "heading", "pitch", "direction"});
                    Waypoint w;
                    w.name = name(e, c);
                    w.line = e.Mark().is_null() ? 0 : e.Mark().line + 1;
                    once(names, w.name, e["name"], c, "waypoint");
                    const YAML::Node gn = e["geo"];
                    const bool geo = gn.IsDefined() && !gn.IsNull();
                    if (geo && e["position"].IsDefined())
                        fail(gn, c + ": give either 'position' or 'geo', not both");
                    const YAML::Node pn = geo ? gn : require(e, "position", c);
                    const Eigen::Vector3d p = geo ? geoPosition(gn, m, c, 3) : vector<3>(pn, "position", c, "[x, y, z]");
                    const YAML::Node hn = e["heading"], pin = e["pitch"], dn = e["direction"];
                    const bool hasHeading = hn.IsDefined() && !hn.IsNull();
                    const bool hasPitch = pin.IsDefined() && !pin.IsNull();
                    const bool hasDirection = dn.IsDefined() && !dn.IsNull();
                    if (hasDirection && (hasHeading || hasPitch))
                        fail(dn, c + ": give either 'heading'/'pitch' or 'direction', not both");
                    if (hasDirection)
                    {
                        const Eigen::Vector3d d = vector<3>(dn, "direction", c, "[x, y, z]");
                        if (!(d.norm() > 0.0))
                            fail(dn, c + ": field 'direction' must not be the zero vector");
                        w.configuration = Configuration(p, d);
                    }
                    else
                    {
                        if (!hasHeading)
                            fail(e, c + ": missing field 'heading' (or 'direction')");
                        const double heading = number(hn, "heading", c);
                        const double pitch = hasPitch ? number(pin, "pitch", c) : 0.0;
                        if (pitch < -90.0 || pitch > 90.0)
                            fail(pin, c + ": field 'pitch' must be in [-90, 90] degrees, got " + pin.Scalar());
                        w.configuration = Configuration::fromHeadingPitch(p, degToRad(heading), degToRad(pitch));
                    }
                    try  // within what the solvers serve, alone and from the waypoint before
                    {
                        if (m.waypoints.empty())
                            checkPairInRange(w.configuration, w.configuration, c);
                        else
                            checkPairInRange(m.waypoints.back().configuration, w.configuration,
                                             c + " (from waypoint '" + m.waypoints.back().name + "')");
                    }
                    catch (const std::invalid_argument &err)
                    {
                        fail(pn, err.what());
                    }
                    const Hit hit = m.world.collidingWith(p);
                    if (hit)
                    {
                        std::ostringstream s;
                        s << c << ": position (" << p.x() << ", " << p.y() << ", " << p.z() << ") ";
                        if (hit.kind == HitKind::Ground)
                            s << "is below the ground";
                        else if (hit.kind == HitKind::MinAltitude)
                            s << "is below the minimum altitude " << m.world.minAltitude() << " m";
                        else if (hit.kind == HitKind::Obstacle)
                        {
                            const Obstacle &o = m.world.obstacles()[static_cast<std::size_t>(hit.obstacle)];
                            s << "is inside " << (o.kind == Obstacle::Kind::Building ? "building '" : "cylinder '")
                              << o.name << "'";
                        }
                        else
                            s << "is outside the world bounds";
                        fail(pn, s.str());
                    }
                    m.waypoints.push_back(std::move(w));
                }
            }

            Mission mission(const YAML::Node &root) const
            {
                Mission m;
                m.file = file_;
                if (!root.IsDefined() || root.IsNull())
                    throw MissionError(file_, 0, 0, "the mission is empty");
                checkMap(root, "mission", {"vehicle", "world", "waypoints", "wind", "directions", "origin"}, true);
                vehicle(require(root, "vehicle", "mission"), m);
                wind(root, m);
                origin(root, m);
                const YAML::Node w = root["world"];
                if (w.IsDefined() && !w.IsNull())
                    world(w, m);
                waypoints(root, m);
                return m;
            }

        private:
            std::string file_;
        };
    }  // namespace

    MissionError::MissionError(const std::string &file, int line, int column, const std::string &message)
      : std::runtime_error(oneLine(csc3d::location(file, line, column) + ": " + message))
      , file_(file)
      , line_(line)
      , column_(column)
      , message_(message)
    {
    }

    std::string MissionError::location() const { return csc3d::location(file_, line_, column_); }

    Mission Mission::parse(const std::string &yaml, const std::string &sourceName)
    {
        if (yaml.size() > MissionLimits::maxFileBytes)
            throw MissionError(sourceName, 0, 0,
                               "the mission is " + std::to_string(yaml.size()) + " bytes long, at most " +
                                   std::to_string(MissionLimits::maxFileBytes));
        YAML::Node root;
        try
        {
            root = YAML::Load(yaml);
        }
        catch (const YAML::Exception &e)
        {
            const bool known = !e.mark.is_null();
            throw MissionError(sourceName, known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0,
                               "malformed YAML: " + e.msg);
        }
        return Parser(sourceName).mission(root);
    }

    Mission Mission::load(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw MissionError(path, 0, 0, "cannot open the mission file");
        // Read at most one byte more than the bound, so that a larger file is refused unread.
        std::string text;
        char chunk[1 << 16];
        while (text.size() <= MissionLimits::maxFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
            text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (in.bad())
            throw MissionError(path, 0, 0, "cannot read the mission file");
        return parse(text, path);
    }

    const Waypoint *Mission::findWaypoint(const std::string &name) const
    {
        for (const Waypoint &w : waypoints)
            if (w.name == name)
                return &w;
        return nullptr;
    }

    std::vector<Configuration> Mission::configurations() const
    {
        std::vector<Configuration> out;
        out.reserve(waypoints.size());
        for (const Waypoint &w : waypoints)
            out.push_back(w.configuration);
        return out;
    }
}  // namespace csc3d
