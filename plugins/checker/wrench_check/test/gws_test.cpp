// Grasp wrench space with known answers: closure of antipodal contacts under each contact model,
// and load capacities worked out by hand for a pinch.
#include "gws.hpp"

#include <Eigen/LU>

#include <graspbench/rng.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace graspbench::wrench_check {
namespace {

using Vec3 = Eigen::Vector3d;

/// Two contacts on a sphere of radius R at +-R y, normals outward (the antipodal pinch).
std::vector<Contact> antipodal(double R) {
  return {{Vec3(0, R, 0), Vec3(0, 1, 0), 0, 0}, {Vec3(0, -R, 0), Vec3(0, -1, 0), 1, 0}};
}

HullQuality quality(const std::vector<Contact>& contacts, const WrenchModel& model, double length_m) {
  std::vector<int> contact_of;
  Wrenches W = primitive_wrenches(contacts, model, &contact_of);
  W.bottomRows<3>() /= length_m;
  return hull_quality(W);
}

TEST(Gws, AntipodalSoftFingersAreInForceClosure) {
  WrenchModel m;
  m.model = ContactModel::soft_finger;
  m.friction = 0.5;
  const HullQuality q = quality(antipodal(0.03), m, 0.03);
  EXPECT_EQ(q.rank, 6);
  EXPECT_TRUE(q.force_closure);
  EXPECT_GT(q.epsilon, 0.0);
  EXPECT_GT(q.volume, 0.0);
}

TEST(Gws, AntipodalPointContactsCannotResistTorqueAboutTheContactLine) {
  // No torque about the line through both contacts: the wrenches span 5 dimensions.
  WrenchModel m;
  m.model = ContactModel::point;
  m.friction = 0.5;
  const HullQuality q = quality(antipodal(0.03), m, 0.03);
  EXPECT_EQ(q.rank, 5);
  EXPECT_FALSE(q.force_closure);
}

TEST(Gws, AntipodalFrictionlessPointsAreNotInClosure) {
  WrenchModel m;
  m.model = ContactModel::frictionless;
  const HullQuality q = quality(antipodal(0.03), m, 0.03);
  EXPECT_EQ(q.rank, 1);
  EXPECT_FALSE(q.force_closure);
}

TEST(Gws, PrimitiveWrenchesHaveUnitNormalForceAndLieOnTheCone) {
  WrenchModel m;
  m.friction = 0.4;
  m.cone_edges = 8;
  std::vector<int> of;
  const Wrenches W = primitive_wrenches(antipodal(0.05), m, &of);
  ASSERT_EQ(W.cols(), 2 * (8 + 2));
  for (Eigen::Index k = 0; k < W.cols(); ++k) {
    const Vec3 n_in = of[k] == 0 ? Vec3(0, -1, 0) : Vec3(0, 1, 0);
    const Vec3 f = W.col(k).head<3>();
    EXPECT_NEAR(f.dot(n_in), 1.0, 1e-12);
    const double tangential = (f - n_in * f.dot(n_in)).norm();
    EXPECT_TRUE(std::abs(tangential - 0.4) < 1e-12 || tangential < 1e-12);
  }
  // Torsion rays: (2/3) mu a about the normal.
  EXPECT_NEAR(torsion_coefficient_m(m), 2.0 / 3.0 * 0.4 * 0.005, 1e-15);
}

TEST(Gws, EpsilonOfTheAntipodalSoftPinchMatchesItsClosedForm) {
  // Contacts at +-R y, torque scale R, 4 cone edges (along +-x and +-z here) and the two torsion
  // rays g = gamma / R. In the orthonormal coordinates (f_y, tau_y, (f_x +- tau_z)/sqrt2,
  // (f_z +- tau_x)/sqrt2) the wrenches are -e0 + {+-g e1, +-a e3, +-a e4} for one contact and
  // e0 + {+-g e1, +-a e2, +-a e5} for the other, a = sqrt2 mu. The polar body {u : u.w <= 1} is
  // then, for each u0, a box: g|u1| <= 1 - |u0|, a|u3|, a|u4| <= 1 + u0, a|u2|, a|u5| <= 1 - u0.
  // |u|^2 at its corner is convex in u0, so the farthest vertex has u0 = 0 or 1, and
  //   epsilon = 1 / max|u| = 1 / sqrt(max(1/g^2 + 4/a^2, 1 + 8/a^2)).
  const double R = 0.03, patch = 0.005;
  for (double mu : {0.3, 0.5, 1.0}) {
    WrenchModel m;
    m.model = ContactModel::soft_finger;
    m.friction = mu;
    m.cone_edges = 4;
    m.patch_radius_m = patch;
    const double a = std::sqrt(2.0) * mu, g = 2.0 / 3.0 * mu * patch / R;
    const double expected = 1.0 / std::sqrt(std::max(1 / (g * g) + 4 / (a * a), 1 + 8 / (a * a)));
    EXPECT_NEAR(quality(antipodal(R), m, R).epsilon, expected, 1e-9) << "mu " << mu;
  }
}

/// Distance from the origin to the boundary of conv(W), without a hull: it is 1 / max |u| over
/// the polar polytope {u : w_k . u <= 1}, and the farthest point of a polytope is a vertex, so
/// try every 6 of the constraints as equalities (brute-force vertex enumeration).
double epsilon_by_polar_vertices(const Wrenches& W) {
  const int n = static_cast<int>(W.cols());
  double farthest = 0;
  std::vector<int> pick{0, 1, 2, 3, 4, 5};
  while (true) {
    Eigen::Matrix<double, 6, 6> A;
    for (int r = 0; r < 6; ++r) A.row(r) = W.col(pick[static_cast<std::size_t>(r)]).transpose();
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(A);
    if (lu.isInvertible()) {
      const Wrench u = lu.solve(Wrench::Ones());
      if ((u.transpose() * W).maxCoeff() <= 1 + 1e-9) farthest = std::max(farthest, u.norm());
    }
    int i = 5;  // next combination
    while (i >= 0 && pick[static_cast<std::size_t>(i)] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < 6; ++j) pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
  }
  return 1.0 / farthest;
}

TEST(Gws, EpsilonOfThreeContactsAtThirdsOfAnEquator) {
  // Three point contacts at 120 degrees on the equator of a sphere, scale = the radius.
  const double R = 0.04;
  std::vector<Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3;
    const Vec3 n(std::cos(a), std::sin(a), 0);
    contacts.push_back({R * n, n, k, 0});
  }
  WrenchModel m;
  m.model = ContactModel::point;
  m.friction = 0.5;
  m.cone_edges = 8;
  std::vector<int> of;
  Wrenches W = primitive_wrenches(contacts, m, &of);
  W.bottomRows<3>() /= R;
  const HullQuality q = hull_quality(W);
  ASSERT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, epsilon_by_polar_vertices(W), 1e-9);
}

TEST(Gws, EpsilonOfThreeContactsAtThirdsOfAnEquatorMatchesItsHandDerivation) {
  // Three frictional point contacts at p_k = R e_k on the equator of a sphere, e_k = (cos 2 pi k/3,
  // sin 2 pi k/3, 0) (outward normals), theta_k = z x e_k; 4 cone edges (primitive_wrenches puts
  // them along +-theta_k and +-z), torques scaled by rho = R. With f = -e_k + mu s,
  // tau / R = e_k x f = mu e_k x s, and e_k x theta_k = z, e_k x z = -theta_k:
  //   s = +-theta_k:  w = (-e_k +- mu theta_k ; +- mu z)
  //   s = +-z:        w = (-e_k +- mu z      ; -+ mu theta_k).
  // epsilon = 1 / max |u| over the polar polytope {u = (x, m) : u . w <= 1 for the 12 w} (the
  // nearest facet of the hull is the farthest vertex of its polar). With c_k = -x . e_k,
  // d_k = x . theta_k, beta = m_z and g_k = x_z - m . theta_k the 12 constraints read
  //   c_k + mu |d_k + beta| <= 1,   c_k + mu |g_k| <= 1.
  // Three unit vectors 120 degrees apart sum to 0 and sum_k (v . e_k)^2 = (3/2) |v|^2 in the
  // plane, so sum c_k = 0, |x_xy|^2 = (2/3) sum c_k^2, d_k = (c_{k-1} - c_{k+1}) / sqrt3, the mean
  // of g is x_z and |m_xy|^2 = (2/3) sum (g_k - x_z)^2. With p_k = 1 - c_k >= 0 (sum p_k = 3):
  //   |u|^2 = (2/3)(sum p_k^2 - 3) + beta^2 + (2/3) sum g_k^2 - (mean g)^2,
  //   |g_k| <= p_k / mu,   |d_k + beta| <= p_k / mu.
  // For given p, g_k = +-p_k / mu with the signs that make |sum g_k| smallest, and beta at the
  // end of its interval farthest from 0. The farthest vertex saturates one contact's normal
  // constraint (p_0 = 0; a scan of the whole simplex p when deriving found no larger value): then
  // g_0 = 0 and beta = -d_0. Put p_1 = 3/2 - t, p_2 = 3/2 + t, so beta = -d_0 = 2t / sqrt3,
  // |u|^2 = 1 + (8/3) t^2 + (3 + (8/9) t^2) / mu^2, which grows with |t| until contact 1's torque
  // constraint |d_1 + beta| = (3/2 + 3t) / sqrt3 <= (3/2 - t) / mu binds:
  //   t* = (3/2)(sqrt3 - mu) / (3 mu + sqrt3)   (mu <= sqrt3; contact 2's then holds), and
  //   epsilon = 1 / sqrt(1 + (8/3) t*^2 + (3 + (8/9) t*^2) / mu^2);
  // mu = 0.5: t* = 0.5718, epsilon = 0.25790; mu = sqrt3: t* = 0, epsilon = 1 / sqrt2.
  const double R = 0.04;
  std::vector<Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3;
    const Vec3 e(std::cos(a), std::sin(a), 0);
    contacts.push_back({R * e, e, k, 0});
  }
  for (double mu : {0.3, 0.5, 1.0, std::sqrt(3.0)}) {
    WrenchModel m;
    m.model = ContactModel::point;
    m.friction = mu;
    m.cone_edges = 4;
    std::vector<int> of;
    Wrenches W = primitive_wrenches(contacts, m, &of);
    W.bottomRows<3>() /= R;
    const double t = 1.5 * (std::sqrt(3.0) - mu) / (3 * mu + std::sqrt(3.0));
    const double expected = 1.0 / std::sqrt(1 + 8.0 / 3.0 * t * t + (3 + 8.0 / 9.0 * t * t) / (mu * mu));
    const HullQuality q = hull_quality(W);
    ASSERT_TRUE(q.force_closure) << "mu " << mu;
    EXPECT_NEAR(q.epsilon, expected, 1e-9) << "mu " << mu;
  }
}

// ---- Loads on a pinch: two soft contacts at +-q y_G, normals +-y_G, the load along z_G (an
// edge direction of both cones) acting at a lever d along x_G from the contacts' midpoint.
// Each contact needs T = a mg / 2 of friction and tau = a mg d / 2 of torsion; the inner
// polytope of the limit surface allows T / mu + tau / gamma <= F, so
//   alpha* = F / (mg / (2 mu) + mg d / (2 gamma)),  gamma = (2/3) mu a.

double pinch_capacity(double d_m, double F_n, double mu, double patch_m, double weight_n) {
  WrenchModel m;
  m.friction = mu;
  m.patch_radius_m = patch_m;
  m.centre_of_mass_m = Vec3(d_m, 0, 0);
  std::vector<int> of;
  const std::vector<Contact> contacts = antipodal(0.02);
  const Wrenches W = primitive_wrenches(contacts, m, &of);
  std::vector<int> side(of.size());
  for (std::size_t k = 0; k < of.size(); ++k) side[k] = contacts[static_cast<std::size_t>(of[k])].side;
  LoadCapacity capacity(W, side, 2, F_n);
  Wrench load = Wrench::Zero();
  load[2] = weight_n;
  return capacity.max_scale(load);
}

TEST(Gws, CentredPinchCarriesTwiceMuTimesTheGripForce) {
  EXPECT_NEAR(pinch_capacity(0.0, 40, 0.5, 0.005, 4.905), 2 * 0.5 * 40 / 4.905, 1e-6);
}

TEST(Gws, OffCentrePinchNeedsTorsionAndCarriesLess) {
  const double mu = 0.5, a = 0.005, F = 40, mg = 4.905, d = 0.05;
  const double gamma = 2.0 / 3.0 * mu * a;
  EXPECT_NEAR(pinch_capacity(d, F, mu, a, mg), F / (mg / (2 * mu) + mg * d / (2 * gamma)), 1e-6);
}

TEST(Gws, MinkowskiSumCountsEveryChoiceIncludingNone) {
  WrenchModel m;
  m.model = ContactModel::point;
  m.cone_edges = 4;
  std::vector<int> of;
  const Wrenches W = primitive_wrenches(antipodal(0.02), m, &of);
  EXPECT_EQ(minkowski_sum_with_zero(W, of, 2, 1000).cols(), 25);
  EXPECT_EQ(minkowski_sum_with_zero(W, of, 2, 24).cols(), 0);  // over the cap: not built
}

// ---- L-infinity epsilon of two contacts from the face pairs, against Qhull on the Minkowski sum
// (GraspIt!'s construction, the method before). Random two-contact grasps: contact points within
// 3 cm of the centre of mass, normals within ~35 degrees of opposing, soft fingers of each cone
// size, friction and patch; a good part is not in force closure (epsilon 0 then).

Vec3 random_unit(Rng& rng) {
  const Vec3 v(standard_normal(rng), standard_normal(rng), standard_normal(rng));
  return v.normalized();
}

TEST(Gws, LinfEpsilonFromFacePairsEqualsTheMinkowskiHull) {
  Rng rng = make_rng(14, 0, "linf");
  double max_deviation = 0;
  int in_closure = 0;
  const int cases = 60;
  for (int i = 0; i < cases; ++i) {
    WrenchModel m;
    m.cone_edges = 4 + 2 * (i % 3);  // 4, 6, 8: up to 11 x 11 sums
    m.friction = uniform_real(rng, 0.2, 1.2);
    m.patch_radius_m = uniform_real(rng, 0.002, 0.015);
    m.centre_of_mass_m = 0.01 * Vec3(standard_normal(rng), standard_normal(rng), standard_normal(rng));
    const Vec3 axis = random_unit(rng);
    std::vector<Contact> contacts;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      const Vec3 p = s * 0.03 * axis + 0.01 * Vec3(standard_normal(rng), standard_normal(rng), standard_normal(rng));
      const Vec3 n = (s * axis + 0.35 * random_unit(rng)).normalized();
      contacts.push_back({p, n, side, 0});
    }
    std::vector<int> of;
    Wrenches W = primitive_wrenches(contacts, m, &of);
    W.bottomRows<3>() /= 0.05;
    const HullQuality l1 = hull_quality(W);
    ASSERT_EQ(l1.rank, 6);
    in_closure += l1.force_closure ? 1 : 0;
    const HullQuality minkowski = hull_quality(minkowski_sum_with_zero(W, of, 2, 1000));
    ASSERT_TRUE(minkowski.error.empty()) << minkowski.error;
    const double faces = epsilon_linf_two_contacts(W, of, m);
    ASSERT_TRUE(std::isfinite(faces)) << "case " << i;
    EXPECT_GE(faces, 0.0);  // the origin (no force anywhere) is in the L-infinity GWS
    EXPECT_NEAR(faces, std::max(minkowski.epsilon, 0.0), 1e-9) << "case " << i;
    max_deviation = std::max(max_deviation, std::abs(faces - std::max(minkowski.epsilon, 0.0)));
  }
  // Both kinds of grasp were drawn.
  EXPECT_GT(in_closure, cases / 5);
  EXPECT_LT(in_closure, cases - cases / 5);
  std::printf("L-infinity epsilon, face pairs vs Minkowski hull: max |deviation| %.3g over %d grasps (%d in closure)\n",
              max_deviation, cases, in_closure);
}

TEST(Gws, LinfEpsilonFromFacePairsDeclinesWhatItDoesNotModel) {
  WrenchModel m;
  std::vector<int> of;
  for (ContactModel model : {ContactModel::frictionless, ContactModel::point}) {
    m.model = model;
    const Wrenches W = primitive_wrenches(antipodal(0.03), m, &of);
    EXPECT_TRUE(std::isnan(epsilon_linf_two_contacts(W, of, m)));
  }
  m.model = ContactModel::soft_finger;
  std::vector<Contact> three = antipodal(0.03);
  three.push_back({Vec3(0.03, 0, 0), Vec3(1, 0, 0), 0, 1});
  const Wrenches W = primitive_wrenches(three, m, &of);
  EXPECT_TRUE(std::isnan(epsilon_linf_two_contacts(W, of, m)));
}

}  // namespace
}  // namespace graspbench::wrench_check
