// Spot values and identities of the exact Fresnel equations and Snell's law (fresnel.h).
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "glassbench/raytrace/fresnel.h"

namespace glassbench {
namespace {

double deg(double d) { return d * glm::pi<double>() / 180.0; }

TEST(Fresnel, NormalIncidenceGives004For15) {
    // ((n - 1) / (n + 1))^2 = (0.5 / 2.5)^2 = 0.04 for both polarisations; exact up to rounding.
    const FresnelTerms f = fresnel_dielectric(1.0, 1.0, 1.5);
    EXPECT_NEAR(f.rs, 0.04, 1e-15);
    EXPECT_NEAR(f.rp, 0.04, 1e-15);
    EXPECT_FALSE(f.tir);
    EXPECT_DOUBLE_EQ(f.cos_t, 1.0);
}

TEST(Fresnel, FortyFiveDegreesIntoGlassMatchesTabulatedAmplitudes) {
    // |r_p| = 0.0920134 and |r_s| = 0.3033370 at 45 deg, n = 1.5 (7 significant digits given, so
    // the amplitudes are compared to 5e-8).
    const FresnelTerms f = fresnel_dielectric(std::cos(deg(45.0)), 1.0, 1.5);
    EXPECT_NEAR(std::sqrt(f.rp), 0.0920134, 5e-8);
    EXPECT_NEAR(std::sqrt(f.rs), 0.3033370, 5e-8);
    EXPECT_NEAR(f.average(), 0.5 * (0.0920134 * 0.0920134 + 0.3033370 * 0.3033370), 1e-7);
}

TEST(Fresnel, EightyDegreesIntoGlassMatchesSpotValue) {
    // Reference value to 15 digits; the evaluation is a handful of well-conditioned operations.
    EXPECT_NEAR(fresnel_dielectric(std::cos(deg(80.0)), 1.0, 1.5).average(), 0.387704354691473, 1e-14);
}

TEST(Fresnel, GlassToAirAtFortyFiveDegreesIsTotalInternalReflection) {
    // sin t = 1.5 sin 45 = 1.06 > 1.
    const FresnelTerms f = fresnel_dielectric(std::cos(deg(45.0)), 1.5, 1.0);
    EXPECT_TRUE(f.tir);
    EXPECT_EQ(f.rs, 1.0);
    EXPECT_EQ(f.rp, 1.0);
    EXPECT_EQ(f.average(), 1.0);
}

TEST(Fresnel, BrewsterAngleCancelsThePPolarisation) {
    // tan(theta_B) = n2 / n1: r_p = 0 up to rounding of the angle (~1e-16, squared).
    const double brewster = std::atan(1.5);
    const FresnelTerms f = fresnel_dielectric(std::cos(brewster), 1.0, 1.5);
    EXPECT_LT(f.rp, 1e-30);
    EXPECT_GT(f.rs, 0.1);
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
    const FresnelTerms f = fresnel_dielectric(0.0, 1.0, 1.5);
    EXPECT_DOUBLE_EQ(f.rs, 1.0);
    EXPECT_DOUBLE_EQ(f.rp, 1.0);
}

TEST(Fresnel, ReflectanceIsReciprocalBetweenTheTwoSides) {
    // R(theta_i, n1 -> n2) = R(theta_t, n2 -> n1) per polarisation (Stokes relations).
    for (double a = 0.0; a < 89.9; a += 7.3) {
        const FresnelTerms in = fresnel_dielectric(std::cos(deg(a)), 1.0, 1.7);
        const FresnelTerms out = fresnel_dielectric(in.cos_t, 1.7, 1.0);
        EXPECT_NEAR(in.rs, out.rs, 1e-13) << a;
        EXPECT_NEAR(in.rp, out.rp, 1e-13) << a;
    }
}

TEST(Fresnel, NeverNaNAndWithinUnitIntervalOverSweep) {
    for (double n_t = 0.5; n_t <= 3.0; n_t += 0.05)
        for (double c = 0.0; c <= 1.0; c += 1.0 / 512.0) {
            const FresnelTerms f = fresnel_dielectric(c, 1.0, n_t);
            ASSERT_TRUE(f.rs >= 0.0 && f.rs <= 1.0) << n_t << " " << c;
            ASSERT_TRUE(f.rp >= 0.0 && f.rp <= 1.0) << n_t << " " << c;
            ASSERT_TRUE(f.cos_t >= 0.0 && f.cos_t <= 1.0) << n_t << " " << c;
        }
}

TEST(Snell, RefractedDirectionObeysSnellsLaw) {
    // n1 sin i = n2 sin t, the refracted ray stays in the plane of incidence and turns towards -n.
    const glm::dvec3 n(0.0, 0.0, 1.0);
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.6, 0.2, -0.7));
    const double cos_i = -glm::dot(d, n);
    const FresnelTerms f = fresnel_dielectric(cos_i, 1.0, 1.5);
    const glm::dvec3 t = refract_direction(d, n, 1.0 / 1.5, cos_i, f.cos_t);
    EXPECT_NEAR(glm::length(t), 1.0, 1e-15);
    EXPECT_NEAR(1.0 * glm::length(glm::cross(d, n)), 1.5 * glm::length(glm::cross(t, n)), 1e-14);
    EXPECT_NEAR(glm::dot(glm::cross(d, n), t), 0.0, 1e-15);
    EXPECT_NEAR(-glm::dot(t, n), f.cos_t, 1e-15);
}

TEST(Snell, ReflectedDirectionMirrorsAboutTheNormal) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.4, 1.0));
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.5, 0.5, -1.0));
    const glm::dvec3 r = reflect_direction(d, n);
    EXPECT_NEAR(glm::dot(r, n), -glm::dot(d, n), 1e-15);
    EXPECT_NEAR(glm::length(glm::cross(d, n) - glm::cross(r, n)), 0.0, 1e-15);  // tangential part kept
}

}  // namespace
}  // namespace glassbench
