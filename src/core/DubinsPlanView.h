// Internal to DubinsAirplaneSolver.cpp, which includes it once: the plan view: the 2D Dubins words at rh, their turns and lengths (docs/dubins-airplane.md section 1), and the constants of the whole construction.
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_DUBINS_PLAN_VIEW_H
#define CSC3D_SRC_CORE_DUBINS_PLAN_VIEW_H

#include "Trigonometry.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Units.h"

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace csc3d
{
    namespace
    {
        constexpr double twoPi = 2.0 * pi;
        /** More whole helix turns than this are not built (the climb would be absurd, and the
            count must stay an int): such a pair has no path within the bound. */
        constexpr double kMaxHelixTurns = 1e6;
        /** A turn of the horizontal path within this of a whole turn is no turn (rounding). */
        constexpr double kAngleSnap = 1e-10;

        double mod2pi(double a)
        {
            // fmod is exact, and so is the one subtraction of 2 pi from a in [2 pi, 4 pi) (Sterbenz);
            // on (-2 pi, 0) fmod is a itself: the same result without the division for every
            // angle the words give
            if (a >= twoPi && a < 2.0 * twoPi)
                a -= twoPi;
            else if (!(a > -twoPi && a < twoPi))
                a = std::fmod(a, twoPi);
            if (a < 0.0)
                a += twoPi;
            if (a >= twoPi - kAngleSnap)
                a = 0.0;
            return a;
        }

        int firstSense(DubinsWord w)
        {
            switch (w)
            {
                case DubinsWord::LSL:
                case DubinsWord::LSR:
                case DubinsWord::LRL:
                    return 1;
                default:
                    return -1;
            }
        }

        int lastSense(DubinsWord w)
        {
            switch (w)
            {
                case DubinsWord::LSL:
                case DubinsWord::RSL:
                case DubinsWord::LRL:
                    return 1;
                default:
                    return -1;
            }
        }

        bool isCCC(DubinsWord w) { return w == DubinsWord::RLR || w == DubinsWord::LRL; }

        DubinsWord cscWord(int s1, int s2)
        {
            if (s1 > 0)
                return s2 > 0 ? DubinsWord::LSL : DubinsWord::LSR;
            return s2 > 0 ? DubinsWord::RSL : DubinsWord::RSR;
        }

        constexpr std::array<DubinsWord, 6> kWords{DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                                   DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};

        /** The horizontal Dubins path of one word: turning angles a1, a2 (radians) and the
            middle piece, a straight length (CSC) or the middle turn's angle (CCC). */
        struct Turns
        {
            double a1{0.0}, mid{0.0}, a2{0.0};
            /** The unit direction of the straight segment (a word with one). */
            Eigen::Vector2d u{Eigen::Vector2d::UnitX()};
        };

        /** A heading chi and its left normal (-sin chi, cos chi), computed once for every
            circle through a point with that heading. */
        struct Heading
        {
            double chi;
            Eigen::Vector2d left;
            /** (cos chi, sin chi). */
            Eigen::Vector2d unit() const { return {left.y(), -left.x()}; }
        };

        /** The heading \e chi whose (cos chi, sin chi) is \e unit. */
        Heading headingOf(double chi, const Eigen::Vector2d &unit) { return {chi, Eigen::Vector2d(-unit.y(), unit.x())}; }

        Heading headingOf(double chi) { return headingOf(chi, Eigen::Vector2d(std::cos(chi), std::sin(chi))); }

        /** The z component of the cross product of two plane vectors. */
        double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

        /** Centre of the circle of sense \e s (+1 left) through \e p with heading \e h:
            p + s R (-sin chi, cos chi). */
        Eigen::Vector2d centreOf(const Eigen::Vector2d &p, const Heading &h, int s, double R)
        {
            return p + s * R * h.left;
        }

        Eigen::Vector2d centreOf(const Eigen::Vector2d &p, double chi, int s, double R)
        {
            return centreOf(p, headingOf(chi), s, R);
        }

        /** Circles of one sense whose centres are closer than this times R are one circle: the
            direction between them is rounding, so the outer tangent is taken along the start
            heading (the path closes to within twice the distance, well inside closeOnGoal()'s
            tolerance). At 1e-12 a point sampled on a turn, whose rounding puts the centres about
            1e-11 R apart, drew a direction at random, and a path a whole turn too long when it
            fell off the arc. */
        constexpr double kCoincidentCentres = 1e-9;

        /** The straight segment of a CSC word of senses \e s1, \e s2 between circles of radius R
            whose centres differ by \e D (|D| = \e d): its unit direction \e u and length; \e apart
            false for an outer tangent between coincident circles, where u is the start heading
            h0. False when the inner tangent does not exist. */
        bool cscStraight(const Eigen::Vector2d &D, double d, int s1, int s2, double R, const Heading &h0,
                         Eigen::Vector2d &u, double &straight, bool &apart)
        {
            apart = true;
            if (s1 == s2)
            {
                // Outer tangent: the straight segment is parallel to c2 - c1.
                straight = d;
                apart = d > kCoincidentCentres * std::max(1.0, R);
                u = apart ? Eigen::Vector2d(D / d) : h0.unit();
                return true;
            }
            // Inner tangent: c2 - c1 = S u + k n(u), n the left normal and k = (s2 - s1) R,
            // so u = (S (c2 - c1) - k n(c2 - c1)) / d^2, as S^2 + k^2 = d^2.
            if (d < 2.0 * R * (1.0 - 1e-14))
                return false;
            straight = std::sqrt(std::max(0.0, (d - 2.0 * R) * (d + 2.0 * R)));
            const double k = (s2 - s1) * R;
            u = (straight * D - k * Eigen::Vector2d(-D.y(), D.x())) / (d * d);
            return true;
        }

        /** The horizontal Dubins path of word \e w from (p0, chi0) to (p1, chi1) at radius R,
            from the circles' centres (Owen, Beard and McLain 2014, section II); false when the
            word has no path. */
        bool dubins2D(const Eigen::Vector2d &p0, const Heading &h0, const Eigen::Vector2d &p1, const Heading &h1,
                      double R, DubinsWord w, Turns &t)
        {
            const double chi0 = h0.chi, chi1 = h1.chi;
            const int s1 = firstSense(w), s2 = lastSense(w);
            const Eigen::Vector2d c1 = centreOf(p0, h0, s1, R), c2 = centreOf(p1, h1, s2, R);
            const Eigen::Vector2d D = c2 - c1;
            const double d = D.norm();
            if (!std::isfinite(d))
                return false;
            if (!isCCC(w))
            {
                double straight;
                bool apart;
                if (!cscStraight(D, d, s1, s2, R, h0, t.u, straight, apart))
                    return false;
                const double thetaU =
                    s1 != s2 ? fastAtan2(t.u.y(), t.u.x()) : (apart ? fastAtan2(D.y(), D.x()) : chi0);
                t.a1 = mod2pi(s1 * (thetaU - chi0));
                t.mid = straight;
                t.a2 = mod2pi(s2 * (chi1 - thetaU));
                return true;
            }
            // CCC: a middle circle of the opposite sense touching both (centres 2R apart). Of
            // its two places the one whose middle turn is the longer (at least half a turn) is
            // taken: the only CCC path that can be a shortest Dubins path (Dubins 1957). Where the
            // outer circles are one (kCoincidentCentres), the middle turn is none or a whole turn
            // as rounding falls, and the path at best the CSC word's on that circle: none.
            if (d > 4.0 * R || !(d > kCoincidentCentres * std::max(1.0, R)))
                return false;
            // the middle circle's centre c3 = (c1 + c2) / 2 + side h n (n the left normal of
            // D), and the joins halfway to it: m1 - c1 = (D / 2 + side h n) / 2 at the angle
            // phi + side beta, m2 - c2 = (-D / 2 + side h n) / 2 at phi + pi - side beta, with
            // phi the angle of D and beta = atan2(h, d / 2); the heading at a point of a circle
            // of sense s is the angle of its radius there plus s pi / 2
            const double phi = fastAtan2(D.y(), D.x());
            const double h = std::sqrt(std::max(0.0, 4.0 * R * R - 0.25 * d * d));
            const double beta = fastAtan2(h, 0.5 * d);
            bool found = false;
            double best = -1.0;
            for (int side = -1; side <= 1; side += 2)
            {
                const double chiA = phi + side * beta + s1 * halfPi, chiB = phi + pi - side * beta + s2 * halfPi;
                Turns c;
                c.a1 = mod2pi(s1 * (chiA - chi0));
                c.mid = mod2pi(-s1 * (chiB - chiA));
                c.a2 = mod2pi(s2 * (chi1 - chiB));
                if (c.mid > best)
                {
                    best = c.mid;
                    t = c;
                    found = true;
                }
            }
            return found;
        }

        bool dubins2D(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1, double R,
                      DubinsWord w, Turns &t)
        {
            return dubins2D(p0, headingOf(chi0), p1, headingOf(chi1), R, w, t);
        }

        double horizontalLength(const Turns &t, double R, DubinsWord w)
        {
            return R * (t.a1 + t.a2) + (isCCC(w) ? R * t.mid : t.mid);
        }

        /** Below this sine of the angle between two of h0, u and h1 (of positive cosine), the
            turns of an outer word are not told apart from a whole turn without their angles. */
        constexpr double kTurnSideSine = 1e-6;

        /** horizontalLength() of dubins2D() for word \e w, into \e L (false: no path). For a word
            of two turns of one sense s the turns sum to Delta = mod2pi(s (chi1 - chi0)), or
            Delta + 2 pi when the straight's direction u is not on the arc swept from h0 to h1 in
            that sense, which the signs of cross products tell: the length without an atan2, the
            straight alone (t.mid, t.u) into \e t, and \e turned false. Otherwise (another word,
            or u, h0 and h1 too close to tell) dubins2D() into \e t, \e turned true. */
        bool dubinsLength(const Eigen::Vector2d &p0, const Heading &h0, const Eigen::Vector2d &p1, const Heading &h1,
                          double R, DubinsWord w, double &L, Turns &t, bool &turned)
        {
            const int s = firstSense(w);
            if (!isCCC(w) && s == lastSense(w))
            {
                const Eigen::Vector2d D = centreOf(p1, h1, s, R) - centreOf(p0, h0, s, R);
                const double d = D.norm();
                Eigen::Vector2d u;
                double straight;
                bool apart;
                // the unit headings, and the sines (in sense s) and cosines between them and u
                const Eigen::Vector2d e0 = h0.unit(), e1 = h1.unit();
                if (std::isfinite(d) && cscStraight(D, d, s, s, R, h0, u, straight, apart) && apart)
                {
                    auto sine = [s](const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return s * cross2(a, b); };
                    const double s0u = sine(e0, u), su1 = sine(u, e1), s01 = sine(e0, e1);
                    auto near = [](double sn, double cs) { return std::abs(sn) < kTurnSideSine && cs > 0.0; };
                    if (!near(s0u, e0.dot(u)) && !near(su1, u.dot(e1)) && !near(s01, e0.dot(e1)))
                    {
                        // on the arc: within its first half turn when it is at most half a turn,
                        // else outside the other half turn that completes it
                        const bool onArc = s01 >= 0.0 ? (s0u >= 0.0 && su1 >= 0.0) : !(s0u < 0.0 && su1 < 0.0);
                        const double delta = mod2pi(s * (h1.chi - h0.chi));
                        L = R * (delta + (onArc ? 0.0 : twoPi)) + straight;
                        t.mid = straight;
                        t.u = u;
                        turned = false;
                        return true;
                    }
                }
            }
            turned = true;
            if (!dubins2D(p0, h0, p1, h1, R, w, t))
                return false;
            L = horizontalLength(t, R, w);
            return true;
        }
    }  // namespace
}  // namespace csc3d

#endif
