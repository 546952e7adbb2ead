// docs/wind.md's eight level pairs in wind, minimum-time, from an independent implementation of
// Techy and Woolsey (2009): airspeed 15 m/s, air-relative turns of radius rh = 34.558 m, air
// headings in degrees, the start at the origin; each path's air length, flight time, word and
// three air-relative pieces. Shared by the core's and the OMPL plugin's wind tests.
#ifndef CSC3D_TESTS_WIND_REFERENCE_CASES_H
#define CSC3D_TESTS_WIND_REFERENCE_CASES_H

#include <array>

namespace csc3d_test
{
    /** One level pair in wind and its minimum-time path. */
    struct WindReferenceCase
    {
        double h0, gx, gy, h1, wx, wy, airLength, time;
        const char *word;
        double p1, p2, p3;
    };

    /** The eight pairs of docs/wind.md. */
    inline const std::array<WindReferenceCase, 8> &windReferenceCases()
    {
        static const std::array<WindReferenceCase, 8> cases{{
            {155.7207, 279.3691, -1.6842, -95.0080, 2.9995, -0.0531, 320.4007, 21.3600, "RSR", 99.8838, 169.1735,
             51.3434},
            {-40.3521, 953.6934, -408.8704, 124.6719, -4.7772, 3.6302, 1839.0026, 122.6002, "LSL", 5.5472, 1739.4681,
             93.9872},
            {8.8373, 92.2439, 714.9075, 12.3890, -3.4845, 8.2981, 496.8519, 33.1235, "LSR", 36.0225, 426.9491, 33.8803},
            {-15.4063, 652.1844, -262.3615, 100.2201, 2.5722, -1.5439, 624.9789, 41.6653, "RSL", 6.0484, 543.1420,
             75.7885},
            {108.9927, -228.4273, -26.1670, 131.4073, -1.2731, -5.8634, 225.1680, 15.0112, "LSR", 36.9628, 164.7618,
             23.4434},
            {118.6572, 449.2424, 175.4012, 61.3901, 4.2934, -7.9099, 558.5159, 37.2344, "RSL", 37.5226, 518.0115,
             2.9818},
            {61.7955, 218.9264, 640.0997, -75.7333, -2.5016, -1.6560, 888.1568, 59.2105, "LSR", 3.6912, 797.8237,
             86.6418},
            {101.9932, 661.9973, 144.3590, 44.6508, 3.7626, 4.6736, 559.2590, 37.2839, "RSL", 67.6172, 458.6108,
             33.0310},
        }};
        return cases;
    }
}  // namespace csc3d_test

#endif
