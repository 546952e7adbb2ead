// Building footprints from GeoJSON (RFC 7946): a FeatureCollection of Polygon and MultiPolygon
// features with a height property, each outer ring covered by cylinders (coverFootprint()).
#include "Footprints.h"

#include "csc3d/core/Format.h"
#include "csc3d/world/Footprint.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <vector>

namespace csc3d
{
    namespace mission_detail
    {
        namespace
        {
            using nlohmann::json;

            /** A footprint that cannot be used: its message. */
            struct BadFeature
            {
                std::string message;
            };

            /** The member \e key of the object \e j, or null (no copy of it). */
            const json *member(const json &j, const char *key)
            {
                if (!j.is_object())
                    return nullptr;
                const auto it = j.find(key);
                return it == j.end() ? nullptr : &*it;
            }

            std::string featureName(const json &f, std::size_t index)
            {
                if (const json *id = member(f, "id"); id && (id->is_string() || id->is_number()))
                    return id->is_string() ? id->get<std::string>() : id->dump();
                const json *p = member(f, "properties");
                if (const json *name = p ? member(*p, "name") : nullptr; name && name->is_string())
                    return name->get<std::string>();
                return "footprint-" + std::to_string(index + 1);
            }

            double heightOf(const json &f, const std::string &property)
            {
                const json *p = member(f, "properties");
                const json *found = p ? member(*p, property.c_str()) : nullptr;
                if (!found)
                    throw BadFeature{"no '" + property + "' property"};
                const json &h = *found;
                double v = 0.0;
                if (h.is_number())
                    v = h.get<double>();
                else if (h.is_string())
                {
                    std::istringstream in(h.get<std::string>());
                    if (!(in >> v) || !(in >> std::ws).eof())
                        throw BadFeature{"property '" + property + "' is not a number"};
                }
                else
                    throw BadFeature{"property '" + property + "' is not a number"};
                if (!(v > 0.0) || !std::isfinite(v))
                    throw BadFeature{"property '" + property + "' must be positive, got " + significantText(v)};
                return v;
            }

            /** The outer ring of a polygon's coordinates in local metres. */
            std::vector<Eigen::Vector2d> outerRing(const json &polygon, const FootprintSource &s, const Mission &m)
            {
                if (!polygon.is_array() || polygon.empty() || !polygon[0].is_array())
                    throw BadFeature{"a polygon has no outer ring"};
                std::vector<Eigen::Vector2d> ring;
                if (polygon[0].size() > FootprintLimits::maxRingPoints)
                    throw BadFeature{std::string("ring: ") + ringProblemName(RingProblem::TooManyPoints) + " (more than " +
                                     std::to_string(FootprintLimits::maxRingPoints) + ")"};
                for (const json &position : polygon[0])
                {
                    if (!position.is_array() || position.size() < 2 || !position[0].is_number() ||
                        !position[1].is_number())
                        throw BadFeature{"a position is not [x, y] numbers"};
                    const double a = position[0].get<double>(), b = position[1].get<double>();
                    if (!s.wgs84)
                    {
                        ring.emplace_back(a, b);
                        continue;
                    }
                    try  // GeoJSON's positions are [longitude, latitude]
                    {
                        ring.push_back(m.frame->toLocal({b, a, m.frame->origin().altitude}).head<2>());
                    }
                    catch (const std::invalid_argument &e)
                    {
                        throw BadFeature{e.what()};
                    }
                }
                const RingProblem problem = checkRing(ring);
                if (problem != RingProblem::None)
                    throw BadFeature{std::string("ring: ") + ringProblemName(problem)};
                return ring;
            }

            /** The polygons of a feature's geometry (pointers into it). */
            std::vector<const json *> polygonsOf(const json &f)
            {
                const json *g = member(f, "geometry");
                const json *type = g ? member(*g, "type") : nullptr, *coordinates = g ? member(*g, "coordinates") : nullptr;
                if (!type || !coordinates)
                    throw BadFeature{"no geometry with a type and coordinates"};
                const std::string name = type->is_string() ? type->get<std::string>() : std::string();
                if (name == "Polygon")
                    return {coordinates};
                std::vector<const json *> out;
                if (name == "MultiPolygon" && coordinates->is_array())
                {
                    for (const json &polygon : *coordinates)
                        out.push_back(&polygon);
                    return out;
                }
                throw BadFeature{"geometry '" + name + "' is not a Polygon or a MultiPolygon"};
            }

            /** Opens \e s's file, refusing one larger than MissionLimits::maxFootprintFileBytes. */
            std::ifstream openFile(const FootprintSource &s)
            {
                std::ifstream in(s.path, std::ios::binary);
                if (!in)
                    throw MissionError(s.file, 0, 0, "cannot open the footprint file '" + s.path + "'");
                in.seekg(0, std::ios::end);
                const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
                if (size > MissionLimits::maxFootprintFileBytes)
                    throw MissionError(s.file, 0, 0, "the footprint file is " + std::to_string(size) + " bytes, more than " +
                                                         std::to_string(MissionLimits::maxFootprintFileBytes));
                in.seekg(0);
                return in;
            }

            /** Adds the cylinders of feature \e i, \e f, or reports it bad (refused or skipped). */
            void addFeature(const json &f, std::size_t i, const FootprintSource &s, double margin, Mission &m,
                            std::map<std::string, int> &names)
            {
                const std::string name = f.is_object() ? featureName(f, i) : "footprint-" + std::to_string(i + 1);
                try
                {
                    if (!f.is_object())
                        throw BadFeature{"not an object"};
                    const double height = heightOf(f, s.heightProperty);
                    std::vector<CoverCircle> circles;
                    for (const json *polygon : polygonsOf(f))
                        for (const CoverCircle &c : coverFootprint(outerRing(*polygon, s, m), s.tolerance))
                            circles.push_back(c);
                    if (m.world.size() + circles.size() > MissionLimits::maxObstacles)
                        throw MissionError(s.file, 0, 0, "feature " + std::to_string(i) + " ('" + name + "'): more than " +
                                                             std::to_string(MissionLimits::maxObstacles) +
                                                             " obstacles in all");
                    std::vector<std::string> taken;
                    for (std::size_t k = 0; k < circles.size(); ++k)
                    {
                        taken.push_back(circles.size() == 1 ? name : name + ":" + std::to_string(k + 1));
                        if (names.count(taken.back()))
                            throw BadFeature{"the name '" + taken.back() + "' is taken by another obstacle"};
                    }
                    for (std::size_t k = 0; k < circles.size(); ++k)
                    {
                        names.emplace(taken[k], 0);
                        m.world.addCylinder(taken[k], circles[k].centre, circles[k].radius + margin, height);
                    }
                }
                catch (const BadFeature &bad)
                {
                    const std::string what = "feature " + std::to_string(i) + " ('" + name + "'): " + bad.message;
                    if (!s.skipInvalid)
                        throw MissionError(s.file, 0, 0, what + " (invalid: skip would leave it out)");
                    m.skippedFootprints.push_back({s.file, i, what});
                }
            }
        }  // namespace

        void addFootprints(const FootprintSource &s, double margin, Mission &m, std::map<std::string, int> &names)
        {
            if (s.wgs84 && !m.frame)
                throw MissionError(s.file, 0, 0, "footprints in WGS84 need the mission's 'origin'");
            std::ifstream in = openFile(s);
            // Streamed: each element of the top-level 'features' array is handled when its
            // parse ends and then dropped, so that memory holds one feature at a time.
            std::string key;             // the top-level key being read
            bool inFeatures = false;     // inside the top-level 'features' array
            bool sawFeatures = false;
            std::size_t index = 0;
            const json::parser_callback_t take = [&](int depth, json::parse_event_t event, json &parsed) {
                using E = json::parse_event_t;
                if (depth == 1 && event == E::key)
                    key = parsed.get<std::string>();
                else if (depth == 1 && event == E::array_start && key == "features")
                    inFeatures = sawFeatures = true;
                else if (depth == 1 && event == E::array_end)
                    inFeatures = false;
                else if (depth == 2 && inFeatures && (event == E::object_end || event == E::array_end || event == E::value))
                {
                    addFeature(parsed, index++, s, margin, m, names);
                    return false;
                }
                return true;
            };
            json root;
            try
            {
                root = json::parse(in, take);
            }
            catch (const json::exception &e)
            {
                throw MissionError(s.file, 0, 0, std::string("not GeoJSON: ") + e.what());
            }
            if (!root.is_object() || root.value("type", std::string()) != "FeatureCollection" || !sawFeatures)
                throw MissionError(s.file, 0, 0, "not a GeoJSON FeatureCollection with a 'features' array");
        }
    }  // namespace mission_detail
}  // namespace csc3d
