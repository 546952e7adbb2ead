#ifndef CSC3D_SRC_MISSION_FOOTPRINTS_H
#define CSC3D_SRC_MISSION_FOOTPRINTS_H

// Building footprints from a GeoJSON file into a mission's world (docs/autopilot.md section 3);
// internal to csc3d::mission, not installed.

#include "csc3d/mission/Mission.h"

#include <map>
#include <string>

namespace csc3d
{
    namespace mission_detail
    {
        /** One 'footprints' entry of a mission file. */
        struct FootprintSource
        {
            /** The GeoJSON file, as the mission names it, and resolved against the mission's folder. */
            std::string file, path;
            /** Coordinates [lon, lat] in WGS84 (GeoJSON's own), or local [x, y] metres. */
            bool wgs84{true};
            /** The feature property that holds the height, metres. */
            std::string heightProperty{"height"};
            /** The covering circles' tolerance (coverFootprint()), metres. */
            double tolerance{3.0};
            /** Skip a bad feature (reporting it in Mission::skippedFootprints) instead of refusing
                the mission. */
            bool skipInvalid{false};
        };

        /** Reads \e source and adds each footprint's covering cylinders (radius grown by
            \e margin) to \e m's world, named from the feature's "id" or "name" property (with
            ":k" for its k-th circle when there are several), \e names holding the obstacle names
            already taken. \throws MissionError naming the file and the feature. */
        void addFootprints(const FootprintSource &source, double margin, Mission &m, std::map<std::string, int> &names);
    }  // namespace mission_detail
}  // namespace csc3d

#endif
