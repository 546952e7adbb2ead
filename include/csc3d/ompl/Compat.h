#ifndef CSC3D_OMPL_COMPAT_H
#define CSC3D_OMPL_COMPAT_H

/** \file
    \brief Everything in csc3d::ompl that depends on the OMPL version, in one place.

    The plugin is written against OMPL 1.5 (Debian 12) and uses only API that OMPL 1.6, 1.7 and
    2.0 keep. What differs between those versions is collected here:

    - the version number itself (OMPL 1.5's `ompl/config.h` may leave `OMPL_VERSION` empty, so
      only the numeric macros are used);
    - the `sanityChecks()` flags for an asymmetric space, the same set OMPL's own
      DubinsStateSpace uses;
    - PathSimplifier's shortcutting between random points of the path, renamed from
      shortcutPath() to partialShortcutPath() in OMPL 1.7 (partialShortcutPath());
    - which classes a release has that older ones lack (the CSC3D_OMPL_HAS_* macros), so that
      the benchmarks and tests that use them name a feature, not a version number;
    - the CMake side (an imported target `ompl::ompl` from OMPL 1.7 on, only variables before)
      is handled in cmake/csc3dOMPLTarget.cmake, not here. */

#include <ompl/base/StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

/** \brief OMPL's version as one integer, major * 1000000 + minor * 1000 + patch. */
#ifdef OMPL_VERSION_VALUE
#define CSC3D_OMPL_VERSION_VALUE (OMPL_VERSION_VALUE)
#else
#define CSC3D_OMPL_VERSION_VALUE (OMPL_MAJOR_VERSION * 1000000 + OMPL_MINOR_VERSION * 1000 + OMPL_PATCH_VERSION)
#endif

/** \brief True when the OMPL being compiled against is at least major.minor.patch. */
#define CSC3D_OMPL_AT_LEAST(major, minor, patch) \
    (CSC3D_OMPL_VERSION_VALUE >= ((major) * 1000000 + (minor) * 1000 + (patch)))

#if !CSC3D_OMPL_AT_LEAST(1, 5, 0)
#error "csc3d::ompl needs OMPL 1.5 or newer"
#endif

/** \brief 1 when OMPL has its 3D Dubins airplane spaces ompl::base::OwenStateSpace,
    VanaStateSpace and VanaOwenStateSpace (`ompl/base/spaces/`, OMPL 1.7 and later), else 0. */
#define CSC3D_OMPL_HAS_AIRPLANE_SPACES (CSC3D_OMPL_AT_LEAST(1, 7, 0) ? 1 : 0)

/** \brief 1 when OMPL has ompl::base::TrochoidStateSpace, the 2D Dubins path in a steady
    wind (`ompl/base/spaces/TrochoidStateSpace.h`, OMPL 2.0 and later), else 0. */
#define CSC3D_OMPL_HAS_TROCHOID_SPACE (CSC3D_OMPL_AT_LEAST(2, 0, 0) ? 1 : 0)

/** \brief 1 when OMPL has ompl::geometric::EITstar and EIRMstar
    (`ompl/geometric/planners/informedtrees/`, OMPL 1.7 and later), else 0. */
#define CSC3D_OMPL_HAS_EITSTAR (CSC3D_OMPL_AT_LEAST(1, 7, 0) ? 1 : 0)

/** \brief 1 when OMPL has the geometric planners new in 2.0: BLITstar
    (`planners/lazyinformedtrees/`), AORRTC, AOXRRTConnect, ATRRT and TRRTstar (`planners/rrt/`),
    else 0. */
#define CSC3D_OMPL_HAS_2_0_PLANNERS (CSC3D_OMPL_AT_LEAST(2, 0, 0) ? 1 : 0)

namespace csc3d
{
    namespace ompl
    {
        /** \brief Version-dependent helpers. */
        namespace compat
        {
            /** \brief The flags for StateSpace::sanityChecks(zero, eps, flags) on a space whose
                distance is a path length that is neither symmetric nor a metric: everything
                except symmetry, the triangle inequality, the bound by getMaximumExtent() (a
                pair with no path reports a penalty above it) and the "continued interpolation"
                test (which needs the path from a midpoint to be the tail of the original path).
                This is the set OMPL's DubinsStateSpace checks when it is not symmetrised. */
            inline unsigned int asymmetricPathLengthSanityFlags()
            {
                using S = ::ompl::base::StateSpace;
                return ~static_cast<unsigned int>(S::STATESPACE_INTERPOLATION | S::STATESPACE_TRIANGLE_INEQUALITY |
                                                  S::STATESPACE_DISTANCE_BOUND | S::STATESPACE_DISTANCE_SYMMETRIC);
            }

            /** \brief Shortens \e path by PathSimplifier's shortcuts between random points of
                its edges, at most \e maxSteps attempts (0: as many as the path has states), as
                PathSimplifier::simplify() does; true when the path changed. The function is
                PathSimplifier::shortcutPath() in OMPL 1.5 and 1.6 and partialShortcutPath() from
                OMPL 1.7 on (1.7 added ropeShortcutPath(), another algorithm). In a CSCStateSpace
                the pieces of edges it keeps are not checked (docs/ompl.md). */
            inline bool partialShortcutPath(::ompl::geometric::PathSimplifier &simplifier,
                                            ::ompl::geometric::PathGeometric &path, unsigned int maxSteps = 0)
            {
#if CSC3D_OMPL_AT_LEAST(1, 7, 0)
                return simplifier.partialShortcutPath(path, maxSteps);
#else
                return simplifier.shortcutPath(path, maxSteps);
#endif
            }

            /** \brief The version of OMPL this was compiled against, "major.minor.patch". */
            inline const char *omplVersionString()
            {
#define CSC3D_OMPL_STR2(x) #x
#define CSC3D_OMPL_STR(x) CSC3D_OMPL_STR2(x)
                return CSC3D_OMPL_STR(OMPL_MAJOR_VERSION) "." CSC3D_OMPL_STR(OMPL_MINOR_VERSION) "." CSC3D_OMPL_STR(
                    OMPL_PATCH_VERSION);
#undef CSC3D_OMPL_STR
#undef CSC3D_OMPL_STR2
            }
        }  // namespace compat
    }      // namespace ompl
}  // namespace csc3d

#endif
