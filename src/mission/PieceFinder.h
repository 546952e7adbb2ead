// The collision-free piece of a family between two configurations, and the chains of such
// pieces the planner fallback builds from a planner's states. Internal to csc3d::mission.
#ifndef CSC3D_SRC_MISSION_PIECE_FINDER_H
#define CSC3D_SRC_MISSION_PIECE_FINDER_H

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/core/Wind.h"
#include "csc3d/world/World.h"

#include <vector>

namespace csc3d
{
    namespace mission_detail
    {
        /** The best collision-free path of a family between two configurations, as the
            mission needs it: the shortest whose flight-path angle stays within a bound and which
            clears the world. */
        struct PieceFinder
        {
            /** The world checked against. */
            const World *world{nullptr};
            /** The solver (its radius model) of the CSC paths. */
            const CSCSolver *solver{nullptr};
            /** The vehicle of the Dubins-airplane paths. */
            const Vehicle *vehicle{nullptr};
            /** The family of the pieces. */
            PathFamily family{PathFamily::CSC};
            /** The bound on the flight-path angle, radians (pi/2 or more: no bound; below pi/2
                for the families other than PathFamily::CSC). */
            double maxPitch{halfPi};
            /** The wind the pieces are flown in (zero: calm): then each piece is the air path of
                the fastest candidate in it (windCandidates()) whose ground path clears. */
            Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
            /** What the configurations' directions mean in wind. */
            DirectionKind directions{DirectionKind::GroundCourse};

            /** The shortest path of the family from \e a to \e b within the pitch bound that
                clears the world: the shortest such CSC variant (CSCSolver::solveShortest), the
                Dubins-airplane path when it clears, or the shorter of the two that clear; a path
                that is not ok when there is none. In wind, the fastest such air path. */
            FlyablePath find(const Configuration &a, const Configuration &b) const;

        private:
            FlyablePath findInWind(const Configuration &a, const Configuration &b) const;
        };

        /** The shortest chain through a subsequence of \e states (first and last always kept)
            whose consecutive pairs \e finder joins: a shortest path over the states. Empty when
            the first and last cannot be joined at all. */
        std::vector<FlyablePath> shortestChain(const std::vector<Configuration> &states, const PieceFinder &finder,
                                               bool shortcut);
        /** Improves a chain of pieces locally: nodes at the piece boundaries and every \e step
            metres along the pieces, then the shortest chain over those nodes whose edges are
            either \e finder's pieces or the original pieces between consecutive boundaries (so
            the result is never longer than \e chain). Repeated up to \e rounds times while it
            shortens the chain by more than 0.1 %. */
        std::vector<FlyablePath> refineChain(std::vector<FlyablePath> chain, const PieceFinder &finder, double step,
                                             int rounds);
    }  // namespace mission_detail
}  // namespace csc3d

#endif
