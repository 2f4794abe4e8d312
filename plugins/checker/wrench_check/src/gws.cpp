#include "gws.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>

extern "C" {
#include <glpk.h>
#include <libqhull_r/qhull_ra.h>
}

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace graspbench::wrench_check {

namespace {

/// Any unit vector perpendicular to the unit vector `n`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(a).normalized();
}

Wrench wrench_at(const Eigen::Vector3d& r, const Eigen::Vector3d& f, const Eigen::Vector3d& extra_torque) {
  Wrench w;
  w.head<3>() = f;
  w.tail<3>() = r.cross(f) + extra_torque;
  return w;
}

/// Qhull prints its errors here: qhull's diagnostics are not the checker's output.
FILE* qhull_sink() {
  static FILE* sink = std::fopen("/dev/null", "w");
  return sink ? sink : stderr;
}

}  // namespace

double torsion_coefficient_m(const WrenchModel& model) { return 2.0 / 3.0 * model.friction * model.patch_radius_m; }

Wrenches primitive_wrenches(const std::vector<Contact>& contacts, const WrenchModel& model,
                            std::vector<int>* contact_of) {
  const int edges = model.model == ContactModel::frictionless ? 0 : model.cone_edges;
  const int per_contact = model.model == ContactModel::frictionless ? 1
                          : model.model == ContactModel::point      ? edges
                                                                    : edges + 2;
  Wrenches W(6, static_cast<Eigen::Index>(contacts.size()) * per_contact);
  contact_of->clear();
  Eigen::Index col = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    const Eigen::Vector3d n_in = -c.normal_out.normalized();  // the finger pushes into the object
    const Eigen::Vector3d r = c.point_m - model.centre_of_mass_m;
    const Eigen::Vector3d t1 = perpendicular(n_in), t2 = n_in.cross(t1);
    if (model.model == ContactModel::frictionless) {
      W.col(col++) = wrench_at(r, n_in, Eigen::Vector3d::Zero());
    } else {
      for (int j = 0; j < edges; ++j) {
        const double phi = 2.0 * M_PI * j / edges;
        const Eigen::Vector3d f = n_in + model.friction * (std::cos(phi) * t1 + std::sin(phi) * t2);
        W.col(col++) = wrench_at(r, f, Eigen::Vector3d::Zero());
      }
      if (model.model == ContactModel::soft_finger) {
        // Pure torsion about the normal: with the cone edges these span the inner polytope of
        // the elliptic limit surface (tangential force and torsion traded off linearly).
        const double gamma = torsion_coefficient_m(model);
        W.col(col++) = wrench_at(r, n_in, gamma * n_in);
        W.col(col++) = wrench_at(r, n_in, -gamma * n_in);
      }
    }
    contact_of->insert(contact_of->end(), per_contact, static_cast<int>(i));
  }
  return W;
}

HullQuality hull_quality(const Wrenches& scaled) {
  HullQuality q;
  if (scaled.cols() == 0) return q;
  // Qhull needs a full-dimensional point set; fewer dimensions means no force closure.
  const Eigen::Matrix<double, 6, 6> gram = scaled * scaled.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(gram);
  const double largest = eig.eigenvalues().maxCoeff();
  for (int i = 0; i < 6; ++i) q.rank += eig.eigenvalues()[i] > 1e-12 * std::max(largest, 1e-300) ? 1 : 0;
  if (q.rank < 6 || scaled.cols() < 7) return q;

  std::vector<coordT> points(scaled.data(), scaled.data() + scaled.size());
  // Without pre-merging (Q0) a hull of 16 wrenches costs a third of GraspIt!'s options; when
  // that fails on nearly coplanar wrenches, GraspIt!'s merging options (gws.cpp) take over.
  // Merging or not, coplanar facets share one hyperplane, so epsilon is the same.
  char fast[] = "qhull Q0 Pp FA";
  char merging[] = "qhull Pp Qx C-0.0001 FA";
  for (char* options : {fast, merging}) {
    qhT qh_qh;
    qhT* qh = &qh_qh;
    qh_zero(qh, qhull_sink());
    const int exitcode = qh_new_qhull(qh, 6, static_cast<int>(scaled.cols()), points.data(), False, options, nullptr,
                                      qhull_sink());
    if (exitcode == 0) {
      double min_distance = std::numeric_limits<double>::infinity();
      facetT* facet;
      FORALLfacets {
        min_distance = std::min(min_distance, -facet->offset);  // inside: normal . x + offset < 0
        ++q.facets;
      }
      q.epsilon = q.facets > 0 ? min_distance : 0.0;
      q.force_closure = q.facets > 0 && min_distance > 1e-9;
      q.volume = qh->totvol;
      q.error.clear();
    } else {
      q.error = "qhull exit code " + std::to_string(exitcode);
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (exitcode == 0) break;
  }
  return q;
}

Wrenches minkowski_sum_with_zero(const Wrenches& scaled, const std::vector<int>& contact_of, int contacts,
                                 long max_points) {
  std::vector<std::vector<Eigen::Index>> columns(static_cast<std::size_t>(contacts));
  for (Eigen::Index c = 0; c < scaled.cols(); ++c) columns[static_cast<std::size_t>(contact_of[c])].push_back(c);
  long count = 1;
  for (const auto& cols : columns) {
    count *= static_cast<long>(cols.size()) + 1;
    if (count > max_points) return Wrenches(6, 0);
  }
  // Mixed-radix counter over the choices (0 = this contact contributes nothing).
  Wrenches sums(6, count);
  std::vector<std::size_t> choice(columns.size(), 0);
  for (long k = 0; k < count; ++k) {
    Wrench s = Wrench::Zero();
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (choice[i] > 0) s += scaled.col(columns[i][choice[i] - 1]);
    }
    sums.col(k) = s;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (++choice[i] <= columns[i].size()) break;
      choice[i] = 0;
    }
  }
  return sums;
}

namespace {

/// A face of one contact's polytope P = conv({0} u W) by a basis of its direction space.
struct Face {
  int dim = 0;
  std::array<Wrench, 4> basis;
};

/// Faces of dimension 1 to 4 of P, indexed by dimension. W holds the k cone edges r_j (a
/// regular polygon about the normal force) and the torsion rays a+ and a-: these are the vertices
/// of a bipyramid B over the polygon, and P is the pyramid with apex 0 over B. Its faces are B's
/// faces G and the cones conv({0} u G).
std::array<std::vector<Face>, 5> contact_faces(const Wrenches& W, int k) {
  std::array<std::vector<Face>, 5> faces;
  auto add = [&faces](std::initializer_list<Wrench> basis) {
    Face f;
    f.basis.fill(Wrench::Zero());
    for (const Wrench& b : basis) f.basis[static_cast<std::size_t>(f.dim++)] = b;
    faces[static_cast<std::size_t>(f.dim)].push_back(f);
  };
  auto r = [&W, k](int j) -> Wrench { return W.col(j % k); };
  for (int j = 0; j < k; ++j) {
    add({r(j + 1) - r(j)});  // polygon edge
    add({r(j)});             // edge from the apex 0
    add({r(j), r(j + 1)});   // cone over a polygon edge
  }
  for (int s = 0; s < 2; ++s) {
    const Wrench a = W.col(k + s);
    add({a});
    for (int j = 0; j < k; ++j) {
      add({r(j) - a});                // bipyramid edge to the torsion vertex
      add({r(j) - a, r(j + 1) - a});  // bipyramid triangle
      add({a, r(j)});                 // cone over that edge
      add({a, r(j), r(j + 1)});       // cone over that triangle
    }
  }
  add({r(1) - r(0), r(2) - r(0), W.col(k) - W.col(k + 1)});  // B
  add({r(0), r(1), r(2), W.col(k)});                          // P
  return faces;
}

/// Orthonormal basis (rows) of the complement of a face's directions, for faces of dimension 3
/// or 4 (a complement of 3 or 2 dimensions).
struct Complement {
  int dim = 0;
  Eigen::Matrix<double, 3, 6> rows = Eigen::Matrix<double, 3, 6>::Zero();
};

Complement complement_of(const Face& f) {
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 4> A(6, f.dim);
  for (int i = 0; i < f.dim; ++i) A.col(i) = f.basis[static_cast<std::size_t>(i)];
  const Eigen::HouseholderQR<Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 4>> qr(A);
  const Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
  Complement c;
  c.dim = 6 - f.dim;
  c.rows.topRows(c.dim) = Q.rightCols(c.dim).transpose();
  return c;
}

}  // namespace

double epsilon_linf_two_contacts(const Wrenches& scaled, const std::vector<int>& contact_of, const WrenchModel& model) {
  // Two point contacts never span 6 dimensions (no torque about the line through them).
  const int k = model.cone_edges;
  const int per_contact = k + 2;
  if (model.model != ContactModel::soft_finger || k < 3 || !(torsion_coefficient_m(model) > 0) ||
      scaled.cols() != 2 * per_contact ||
      contact_of.size() != static_cast<std::size_t>(scaled.cols()) || contact_of.front() != 0 || contact_of.back() != 1) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Fixed-capacity types: no heap in the loop over the ~800 face pairs.
  using ContactWrenches = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 66>;
  using Dots = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 66, 1>;
  const ContactWrenches W[2] = {scaled.leftCols(per_contact), scaled.rightCols(per_contact)};
  const std::array<std::vector<Face>, 5> faces[2] = {contact_faces(W[0], k), contact_faces(W[1], k)};
  double epsilon = std::numeric_limits<double>::infinity();
  // Support of P_0 + P_1 (each contains 0) along +v and -v, per unit length of v.
  auto consider = [&](const Wrench& v) {
    const Dots d0 = W[0].transpose() * v, d1 = W[1].transpose() * v;
    const double up = std::max(0.0, d0.maxCoeff()) + std::max(0.0, d1.maxCoeff());
    const double down = std::max(0.0, -d0.minCoeff()) + std::max(0.0, -d1.minCoeff());
    epsilon = std::min(epsilon, std::min(up, down) / v.norm());
  };
  // Pairs (low, high) of dimensions (2, 3) and (1, 4), the high face from either contact: the
  // normal is the direction of the high face's complement orthogonal to the low face's basis
  // (a cross product in 3-D, a perpendicular in 2-D).
  for (int high = 0; high < 2; ++high) {
    const auto& low_faces = faces[1 - high];
    for (int high_dim = 3; high_dim <= 4; ++high_dim) {
      for (const Face& h : faces[high][static_cast<std::size_t>(high_dim)]) {
        const Complement c = complement_of(h);
        for (const Face& l : low_faces[static_cast<std::size_t>(5 - high_dim)]) {
          Eigen::Vector3d y;
          if (c.dim == 3) {
            const Eigen::Vector3d u0 = c.rows * l.basis[0], u1 = c.rows * l.basis[1];
            y = u0.cross(u1);
            if (!(y.norm() > 1e-9 * u0.norm() * u1.norm())) continue;  // dependent directions: no facet
          } else {
            const Eigen::Vector2d u = c.rows.topRows<2>() * l.basis[0];
            if (!(u.norm() > 0)) continue;
            y = Eigen::Vector3d(-u.y(), u.x(), 0);
          }
          consider(c.rows.transpose() * y);
        }
      }
    }
  }
  return epsilon;
}

LoadCapacity::LoadCapacity(const Wrenches& primitive, const std::vector<int>& side_of, int sides,
                           double grip_force_n) {
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  lp_ = lp;
  columns_ = static_cast<int>(primitive.cols());
  glp_set_obj_dir(lp, GLP_MAX);
  // Rows 1-6: sum_k c_k w_k + alpha load = 0. Rows 7..: normal force per side <= grip force.
  glp_add_rows(lp, 6 + sides);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);
  for (int s = 0; s < sides; ++s) glp_set_row_bnds(lp, 7 + s, GLP_UP, 0.0, grip_force_n);
  glp_add_cols(lp, columns_ + 1);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int k = 0; k < columns_; ++k) {
    glp_set_col_bnds(lp, k + 1, GLP_LO, 0.0, 0.0);
    for (int r = 0; r < 6; ++r) {
      if (primitive(r, k) == 0.0) continue;
      ia.push_back(r + 1);
      ja.push_back(k + 1);
      ar.push_back(primitive(r, k));
    }
    ia.push_back(7 + side_of[static_cast<std::size_t>(k)]);  // each primitive carries 1 N of normal force
    ja.push_back(k + 1);
    ar.push_back(1.0);
  }
  glp_set_col_bnds(lp, columns_ + 1, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp, columns_ + 1, 1.0);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
}

LoadCapacity::~LoadCapacity() { glp_delete_prob(static_cast<glp_prob*>(lp_)); }

double LoadCapacity::max_scale(const Wrench& load) {
  glp_prob* lp = static_cast<glp_prob*>(lp_);
  int ind[7];
  double val[7];
  int n = 0;
  for (int r = 0; r < 6; ++r) {
    if (load[r] == 0.0) continue;
    ++n;
    ind[n] = r + 1;
    val[n] = load[r];
  }
  glp_set_mat_col(lp, columns_ + 1, n, ind, val);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  if (glp_simplex(lp, &parm) != 0) {
    glp_adv_basis(lp, 0);  // a warm start gone singular: restart from a fresh basis
    if (glp_simplex(lp, &parm) != 0) return 0.0;
  }
  const int status = glp_get_status(lp);
  if (status == GLP_UNBND) return std::numeric_limits<double>::infinity();
  return status == GLP_OPT ? glp_get_obj_val(lp) : 0.0;
}

}  // namespace graspbench::wrench_check
