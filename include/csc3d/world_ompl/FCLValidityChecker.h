#ifndef CSC3D_WORLD_OMPL_FCL_VALIDITY_CHECKER_H
#define CSC3D_WORLD_OMPL_FCL_VALIDITY_CHECKER_H

#include "csc3d/world/World.h"
#include "csc3d/ompl/CSCPathValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>
#include <stdexcept>
#include <utility>

namespace csc3d
{
    namespace ompl
    {
        /** \brief The validity checker of a csc3d::World (buildings as cylinders, ground,
            minimum altitude, bounds) for the CSC state space. Header-only: it needs the OMPL
            headers and csc3d::world. Its name is the one the project's users asked for; it
            checks analytically, and FCL is only the world's broad phase (World keeps the
            cylinders in an FCL tree that picks the candidates of each query).

            Assumption about the state: a ompl::base::CompoundState whose component 0 is a
            RealVectorStateSpace::StateType holding the position (x, y, z); the other components
            (heading, pitch) do not affect validity. This is the layout of the CSC state space
            (position, SO2 heading, pitch); the position is read as
            state->as<CompoundState>()->as<RealVectorStateSpace::StateType>(0)->values.

            A state is valid when it satisfies the state space's bounds and World::isStateValid()
            holds for its position; clearance() is World::clearance() (exact, signed, analytic
            distance to the nearest obstacle, the floor or a face of the bounds); checkPath() is
            the exact World::checkPath(), for CSC and Dubins-airplane paths and for paths in wind. Thread-safe, as the world's queries are. */
        class FCLValidityChecker : public CSCPathValidityChecker
        {
        public:
            /** \brief A checker of \e world for the space \e si.
                \throws std::invalid_argument when \e world is null. */
            FCLValidityChecker(const ::ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world)
              : CSCPathValidityChecker(si), world_(std::move(world))
            {
                init();
            }
            /** \brief A checker of \e world for the space \e si.
                \throws std::invalid_argument when \e world is null. */
            FCLValidityChecker(::ompl::base::SpaceInformation *si, std::shared_ptr<const World> world)
              : CSCPathValidityChecker(si), world_(std::move(world))
            {
                init();
            }

            /** \brief The world checked against. */
            const World &world() const { return *world_; }

            /** \brief The position (x, y, z) of \e state (component 0 of the compound state). */
            static Eigen::Vector3d position(const ::ompl::base::State *state)
            {
                const double *v = state->as<::ompl::base::CompoundState>()
                                      ->as<::ompl::base::RealVectorStateSpace::StateType>(0)
                                      ->values;
                return Eigen::Vector3d(v[0], v[1], v[2]);
            }

            /** \brief True when \e state is within the space's bounds and its position is valid
                in the world. */
            bool isValid(const ::ompl::base::State *state) const override
            {
                return si_->satisfiesBounds(state) && world_->isStateValid(position(state));
            }

            /** \brief isValid() and clearance() together. */
            bool isValid(const ::ompl::base::State *state, double &dist) const override
            {
                const Eigen::Vector3d p = position(state);
                dist = world_->clearance(p);
                return si_->satisfiesBounds(state) && world_->isStateValid(p);
            }

            /** \brief Signed distance from the state's position to the nearest invalid region
                of the world (negative inside an obstacle, below the floor or out of bounds). */
            double clearance(const ::ompl::base::State *state) const override
            {
                return world_->clearance(position(state));
            }

            /** \brief Exact check of every point of \e path (World::checkPath()). */
            PathCheckResult checkPath(const CSCPath &path) const override { return world_->checkPath(path); }
            /** \brief Exact check of every point of the Dubins-airplane path \e path
                (World::checkPath()). */
            std::optional<PathCheckResult> checkPath(const DubinsAirplanePath &path) const override
            {
                return world_->checkPath(path);
            }
            /** \brief Exact, conservative check of every point of the ground path of \e path
                (World::checkPath(const WindPath &)). */
            std::optional<PathCheckResult> checkPath(const WindPath &path) const override
            {
                return world_->checkPath(path);
            }

        private:
            void init()
            {
                if (!world_)
                    throw std::invalid_argument("FCLValidityChecker: the world must not be null");
                specs_.clearanceComputationType = ::ompl::base::StateValidityCheckerSpecs::EXACT;
            }

            std::shared_ptr<const World> world_;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
