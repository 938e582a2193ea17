// SPDX-License-Identifier: MIT
// pair_style elfric: the LAMMPS side. Geometry, velocities and forces here; the contact law in contact_model.cpp.
//
// Per contact (2D, discs in the xy plane; LAMMPS's granular styles treat them as spheres):
//   n = (x_i − x_j)/r, t = ẑ × n, ζ = r_i + r_j − r, R = r_i r_j/(r_i + r_j);
//   ξ advances by dt times the tangential velocity of i's contact point relative to j's,
//   v_t = (v_i − v_j)·t − (r_i ω_i + r_j ω_j), with the half-step velocities of velocity Verlet;
//   force on i: F_n n − F_x t, on j the opposite; torque r_i F_x ẑ on i and r_j F_x ẑ on j;
//   F_n = F_z + Tsuji's damping (restitution e < 1: contact_model's normal_force, the approach
//   rate −(v_i − v_j)·n at the half step, the normal mass m_i m_j/(m_i + m_j) of two free bodies).
// Against an atom of a pair's plane type (frozen): E* of a rigid body, R and M_n of the other atom.
// The normal law (hertz or winkler, both on the gap r²/(2R)) is the pair's, chosen in contact_model.
// The lever arm is the radius in both the velocity and the torque, so the friction force does
// exactly the work the engine dissipates (the reduced model's contact point, as elfric's scenes).
// ξ is a scalar along t: when the pair turns, t turns with it and nothing needs projecting; under
// i <-> j, n, t and v_t change sign together, so ξ and the whole state are the same for both atoms.
//
// 3D (spheres): the same normal part; the two-component memory and its frame (contact_model's
// step_contact_3d) are kept from the pair's first body a, the atom of the lower ID, whichever
// atom's neighbor list holds the pair: with s = ±1 (+1 when i is a), n_a = s n, the contact
// points' relative displacement s·dt·[v_i − v_j − (r_i ω_i + r_j ω_j) × n], the pair's rotation
// ½(ω_i + ω_j)·dt. The state is then one object for both atoms (transfer_history copies it), and
// the arithmetic is the same, bit for bit, from either side. Force on i: F_n n + s F_t,a; torque
// −r_i n × F_t,i on i and −r_j n × F_t,i on j.
//
// capacity exact: the contact's slot holds the handle of an exact state of variable size in the
// history fix's exact_store; the fix packs the states wherever the slot's doubles leave the rank.
#include "pair_elfric.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_elfric_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace el = elfric::lammps;

namespace {
constexpr const char* kHistoryId = "NEIGH_HISTORY_ELFRIC";
constexpr const char* kDummyId = "NEIGH_HISTORY_ELFRIC_DUMMY";
enum report_slot { FX, STICK_LEVEL, BANDS, DISSIPATION, ERROR_BOUND, STORED_ENERGY, REPORT_SIZE };
}  // namespace

PairElfric::PairElfric(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  single_extra = REPORT_SIZE;
  svector = new double[single_extra];
  nextra = 1;  // compute pair elfric: c_ID[1] = friction work of all contacts since the pair style was set
  pvector = new double[nextra];
  pvector[0] = 0;
  nondefault_history_transfer = 1;
  beyond_contact = 0;
  // The history fix is created at init; a placeholder keeps its place in the fix list (as pair granular does).
  modify->add_fix(std::string(kDummyId) + " all DUMMY");
}

PairElfric::~PairElfric() {
  delete[] svector;
  delete[] pvector;
  modify->delete_fix(history_ ? kHistoryId : kDummyId);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairElfric::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  materials_.assign(static_cast<std::size_t>((n + 1) * (n + 1)), el::contact_material{});
}

el::contact_material& PairElfric::material(int i, int j) {
  return materials_[static_cast<std::size_t>(i * (atom->ntypes + 1) + j)];
}

// pair_style elfric [capacity N|exact] [dissipation yes|no] [exchange yes|no] [merge least_bound|force_relative]
void PairElfric::settings(int narg, char** arg) {
  capacity_ = 16;
  exchange_ = dissipation_ = true;
  force_relative_ = false;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const bool is_switch = strcmp(arg[iarg], "exchange") == 0 || strcmp(arg[iarg], "dissipation") == 0;
    const bool is_merge = strcmp(arg[iarg], "merge") == 0;
    if (iarg + 1 >= narg || (!is_switch && !is_merge && strcmp(arg[iarg], "capacity") != 0))
      error->all(FLERR, "pair_style elfric: expected 'capacity N|exact', 'dissipation yes|no', 'exchange yes|no' or "
                 "'merge least_bound|force_relative', got '{}'", arg[iarg]);
    if (is_merge) {
      if (strcmp(arg[iarg + 1], "least_bound") != 0 && strcmp(arg[iarg + 1], "force_relative") != 0)
        error->all(FLERR, "pair_style elfric: merge = '{}' must be least_bound or force_relative", arg[iarg + 1]);
      force_relative_ = strcmp(arg[iarg + 1], "force_relative") == 0;
      continue;
    }
    if (is_switch) {
      if (strcmp(arg[iarg + 1], "yes") != 0 && strcmp(arg[iarg + 1], "no") != 0)
        error->all(FLERR, "pair_style elfric: {} = '{}' must be yes or no", arg[iarg], arg[iarg + 1]);
      (strcmp(arg[iarg], "exchange") == 0 ? exchange_ : dissipation_) = strcmp(arg[iarg + 1], "yes") == 0;
      continue;
    }
    try {
      capacity_ = el::parse_capacity(arg[iarg + 1]);
    } catch (const std::invalid_argument& e) {
      error->all(FLERR, "pair_style elfric: {}", e.what());
    }
  }
}

// The optional keywords after 'friction f': [kappa k] [restitution e] [tension allow|clip] [plane T].
PairElfric::coeff_options PairElfric::coeff_keywords(int narg, char** arg) {
  coeff_options o;
  for (int iarg = 7; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if ((key != "kappa" && key != "restitution" && key != "tension" && key != "plane") || iarg + 1 >= narg)
      error->all(FLERR, "pair_coeff for elfric: unknown or incomplete keyword '{}' (expected 'kappa k', 'restitution e', "
                 "'tension allow|clip' or 'plane T')", arg[iarg]);
    const std::string value = arg[iarg + 1];
    if (key == "tension") {
      if (value != "allow" && value != "clip")
        error->all(FLERR, "pair_coeff for elfric: tension = '{}' must be allow or clip", value);
      o.clip_tension = value == "clip";
    } else if (key == "plane") {
      o.plane = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "restitution") {
      o.restitution = utils::numeric(FLERR, arg[iarg + 1], false, lmp);  // checked by set_restitution
    } else {
      o.kappa = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(o.kappa > 0)) error->all(FLERR, "pair_coeff for elfric: kappa = {} must be > 0", o.kappa);
    }
  }
  return o;
}

// pair_coeff I J hertz E nu friction f [kappa k] [restitution e] [tension allow|clip] [plane T]
// pair_coeff I J winkler kz kx friction f [plane T]
void PairElfric::coeff(int narg, char** arg) {
  if (narg < 7 || strcmp(arg[5], "friction") != 0)
    error->all(FLERR, "pair_coeff for elfric: expected 'I J hertz E nu friction f [kappa k] [restitution e] [tension "
               "allow|clip] [plane T]' or 'I J winkler kz kx friction f [plane T]'");
  el::normal_law law = el::normal_law::hertz;
  try {
    law = el::parse_law(arg[2]);
  } catch (const std::invalid_argument& e) {
    error->all(FLERR, "pair_coeff for elfric: {}", e.what());
  }
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double first = utils::numeric(FLERR, arg[3], false, lmp);  // hertz: E; winkler: k_z
  const double second = utils::numeric(FLERR, arg[4], false, lmp);  // hertz: nu; winkler: k_x
  const double friction = utils::numeric(FLERR, arg[6], false, lmp);
  const coeff_options o = coeff_keywords(narg, arg);
  // A plane is one side of one pair of two different types: no wildcards, no plane-plane pair.
  if (o.plane != 0 && (ilo != ihi || jlo != jhi || ilo == jlo || (o.plane != ilo && o.plane != jlo)))
    error->all(FLERR, "pair_coeff for elfric: plane = {} must be one of the two different types I J of this pair_coeff "
               "(single types, no wildcards)", o.plane);
  el::contact_material m{};
  try {
    // Against a plane Hertz takes the rigid body's E*; a foundation's k_z, k_x are the pair's as given.
    m = law == el::normal_law::winkler
            ? el::make_winkler_material(first, second, friction, o.kappa, capacity_, dissipation_)
            : el::make_material(first, second, friction, o.kappa, capacity_, dissipation_, o.plane != 0);
    el::set_restitution(m, o.restitution, o.clip_tension);
    m.force_relative_merge = force_relative_;
  } catch (const std::invalid_argument& e) {
    error->all(FLERR, "pair_coeff for elfric: {}", e.what());
  }
  m.plane_type = o.plane;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      material(i, j) = material(j, i) = m;
      setflag[i][j] = 1;
    }
}

void PairElfric::init_style() {
  three_d_ = domain->dimension == 3;
  if (three_d_ && !atom->tag_enable)
    error->all(FLERR, "pair_style elfric: dimension 3 needs atom IDs (each contact's memory is kept from the atom of "
               "the lower ID): 'atom_modify id no' is not supported");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair_style elfric requires atom_style sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair_style elfric requires ghost velocities: add 'comm_modify vel yes'");
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (material(i, j).capacity != capacity_ || material(i, j).track_dissipation != dissipation_ ||
          material(i, j).force_relative_merge != force_relative_)
        error->all(FLERR, "pair_style elfric: settings changed after pair_coeff {} {}: repeat the pair_coeff", i, j);
  // Only the scalar engine's fixed stacks merge by a rule: exact memory never merges, and the
  // two-component engine has one way to merge (docs/vector.md).
  if (force_relative_ && (three_d_ || capacity_ == el::exact_capacity))
    error->all(FLERR, "pair_style elfric: merge force_relative needs a fixed capacity in dimension 2 (here {}{})",
               three_d_ ? "dimension 3" : "dimension 2", capacity_ == el::exact_capacity ? ", capacity exact" : "");

  check_planes();
  try {
    state_size_ = static_cast<int>(three_d_ ? el::state_doubles_3d(capacity_) : el::state_doubles(capacity_));
  } catch (const std::invalid_argument& e) {
    error->all(FLERR, "pair_style elfric: {}", e.what());
  }
  const bool exact = capacity_ == el::exact_capacity;
  scratch_.assign(static_cast<std::size_t>(state_size_), 0.0);
  const int request = neighbor->request(this, instance_me);
  neighbor->requests[request]->size = 1;
  neighbor->requests[request]->history = 1;
  dt_ = update->dt;

  if (history_ == nullptr)
    history_ = static_cast<FixElfricHistory*>(modify->replace_fix(
        kDummyId, std::string(kHistoryId) + (exact ? " all elfric/history/exact " : " all elfric/history ") +
                      std::to_string(state_size_), 1));
  history_->pair = this;
  history_->forget_on_migration = !exchange_;
  exact_ = history_->exact();
  if ((exact_ != nullptr) != exact)
    error->all(FLERR, "pair_style elfric: capacity changed between runs: define the pair style again");
}

// A plane's atoms must not move: the contact takes the other body's mass alone (as pair granular
// does for frozen atoms) and no plane force may act back. So every one must be in a fix freeze's group.
void PairElfric::check_planes() {
  int frozen_bit = 0;
  const int ifix = modify->find_fix_by_style("^freeze");
  if (ifix >= 0) frozen_bit = modify->fix[ifix]->groupbit;
  int moving = 0;
  for (int k = 0; k < atom->nlocal; k++)
    for (int t = 1; t <= atom->ntypes; t++)
      if (material(atom->type[k], t).plane_type == atom->type[k] && !(atom->mask[k] & frozen_bit)) moving = atom->type[k];
  int any = 0;
  MPI_Allreduce(&moving, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "pair_style elfric: atoms of plane type {} must not move: put them in the group of a 'fix freeze' "
               "(and leave them out of the integrator's group)", any);
}

double PairElfric::init_one(int i, int j) {
  if (!setflag[i][j])
    error->all(FLERR, "pair_style elfric: no pair_coeff for types {} {} (set every pair explicitly)", i, j);
  double largest = 0;  // contact range: the two largest radii of the types (as pair granular without a cutoff)
  for (int k = 0; k < atom->nlocal; k++) largest = std::max(largest, atom->radius[k]);
  double all = 0;
  MPI_Allreduce(&largest, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return 2 * all;
}

double PairElfric::atom2cut(int i) { return 2 * atom->radius[i]; }
double PairElfric::radii2cut(double r1, double r2) { return r1 + r2; }
void PairElfric::reset_dt() { dt_ = update->dt; }
void PairElfric::transfer_history(double* source, double* target) {
  std::memcpy(target, source, sizeof(double) * static_cast<std::size_t>(state_size_));
}

// R* and M_n of contact (i, j): two free spheres, or a sphere against a rigid plane (an atom of the
// pair's plane type: its radius only places the surface, which is flat at the contact).
PairElfric::contact_bodies PairElfric::bodies_of(int i, int j, const el::contact_material& m) const {
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* type = atom->type;
  if (m.plane_type != 0 && type[i] != type[j]) {
    const int body = type[j] == m.plane_type ? i : j;
    return {radius[body], rmass[body]};
  }
  return {radius[i] * radius[j] / (radius[i] + radius[j]), rmass[i] * rmass[j] / (rmass[i] + rmass[j])};
}

void PairElfric::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* type = atom->type;
  const bool advance = !update->setupflag;  // setup recomputes forces without moving the contact

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int* jlist = list->firstneigh[i];
    int* touch = history_->firstflag[i];
    double* states = history_->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], three_d_ ? x[i][2] - x[j][2] : 0.0};
      const double rsq = three_d_ ? del[0] * del[0] + del[1] * del[1] + del[2] * del[2] : del[0] * del[0] + del[1] * del[1];
      const double radsum = radius[i] + radius[j];
      double* state = &states[state_size_ * jj];
      if (!(rsq < radsum * radsum)) {
        if (touch[jj] && exact_) release_exact(state);
        touch[jj] = 0;  // apart: the memory is gone (the engine would clear it too)
        continue;
      }
      const el::contact_material& m = material(type[i], type[j]);
      const contact_pair pair{i, j, std::sqrt(rsq), del, !touch[jj]};
      touch[jj] = 1;
      if (three_d_) contact_3d(pair, m, state, advance);
      else contact_2d(pair, m, state, advance);
    }
  }
}

// F on i (and −F on j), the torques, the friction work and the virial of one contact.
template <int Dim>
inline void PairElfric::apply(const contact_pair& p, const double* f_i, const double* torque_i, const double* torque_j,
                       double dissipation) {
  const int nlocal = atom->nlocal;
  const bool newton = force->newton_pair;
  double** f = atom->f;
  double** torque = atom->torque;
  constexpr int axes = Dim, spin_axis = Dim == 3 ? 0 : 2;  // 2D: forces in xy, torques about z
  for (int k = 0; k < axes; k++) f[p.i][k] += f_i[k];
  for (int k = spin_axis; k < 3; k++) torque[p.i][k] += torque_i[k];
  // A local-ghost pair without newton is computed on both ranks: half the work on each.
  pvector[0] += (newton || p.j < nlocal) ? dissipation : 0.5 * dissipation;
  if (newton || p.j < nlocal) {
    for (int k = 0; k < axes; k++) f[p.j][k] -= f_i[k];
    for (int k = spin_axis; k < 3; k++) torque[p.j][k] += torque_j[k];
  }
  if (evflag) ev_tally_xyz(p.i, p.j, nlocal, newton, 0.0, 0.0, f_i[0], f_i[1], f_i[2], p.del[0], p.del[1], p.del[2]);
}

// The state a contact steps: its own, or a scratch copy in setup force calls.
inline double* PairElfric::working(double* state, bool advance) {
  if (advance) return state;
  return static_cast<double*>(std::memcpy(scratch_.data(), state, sizeof(double) * scratch_.size()));
}

// Inlined into compute's loop: called out of line, the 2D run (lammps/examples/shear.in) took 4 %
// longer than with the step written in the loop (perf: the pair's own share 25 % against 20 %).
[[gnu::always_inline]] inline void PairElfric::contact_2d(const contact_pair& p, const el::contact_material& m, double* state, bool advance) {
  double** v = atom->v;
  double** omega = atom->omega;
  const double* radius = atom->radius;
  const int i = p.i, j = p.j;
  if (p.fresh && !exact_) el::reset_state(m, state);
  const double r = p.r, nx = p.del[0] / r, ny = p.del[1] / r, tx = -ny, ty = nx;
  const double vt = (v[i][0] - v[j][0]) * tx + (v[i][1] - v[j][1]) * ty -
                    (radius[i] * omega[i][2] + radius[j] * omega[j][2]);
  const contact_bodies bodies = bodies_of(i, j, m);
  const double radsum = radius[i] + radius[j];
  const double zeta = radsum - r, dxi = advance ? vt * dt_ : 0.0;
  const auto force_on = exact_ ? step_exact(p, m, bodies.relative_radius, state, zeta, dxi, advance)
                               : el::step_contact(m, bodies.relative_radius, working(state, advance), zeta, dxi);
  // Tsuji's damping with the approach rate at the half-step velocities (those LAMMPS's
  // granular styles use too).
  const double approach = -((v[i][0] - v[j][0]) * nx + (v[i][1] - v[j][1]) * ny);
  const double fn = el::normal_force(m, bodies.relative_radius, radsum - r, force_on.normal, bodies.normal_mass, approach);
  const double f_i[3] = {fn * nx - force_on.tangential * tx, fn * ny - force_on.tangential * ty, 0.0};
  const double torque_i[3] = {0.0, 0.0, radius[i] * force_on.tangential};
  const double torque_j[3] = {0.0, 0.0, radius[j] * force_on.tangential};
  apply<2>(p, f_i, torque_i, torque_j, force_on.dissipation);
}

inline void PairElfric::contact_3d(const contact_pair& p, const el::contact_material& m, double* state, bool advance) {
  double** v = atom->v;
  double** omega = atom->omega;
  const double* radius = atom->radius;
  const int i = p.i, j = p.j;
  const double s = atom->tag[i] < atom->tag[j] ? 1.0 : -1.0;  // +1: i is the pair's first body a
  const double n[3] = {p.del[0] / p.r, p.del[1] / p.r, p.del[2] / p.r};
  const double normal[3] = {s * n[0], s * n[1], s * n[2]};
  if (p.fresh && !exact_) el::reset_state_3d(m, state, normal);
  double lever[3], dv[3];  // r_i ω_i + r_j ω_j; v_i − v_j
  for (int k = 0; k < 3; k++) lever[k] = radius[i] * omega[i][k] + radius[j] * omega[j][k], dv[k] = v[i][k] - v[j][k];
  const double rolled[3] = {lever[1] * n[2] - lever[2] * n[1], lever[2] * n[0] - lever[0] * n[2],
                            lever[0] * n[1] - lever[1] * n[0]};
  const double step = advance ? dt_ : 0.0;
  double slip[3], spin[3];
  for (int k = 0; k < 3; k++) slip[k] = s * (dv[k] - rolled[k]) * step, spin[k] = 0.5 * (omega[i][k] + omega[j][k]) * step;
  const contact_bodies bodies = bodies_of(i, j, m);
  const double zeta = radius[i] + radius[j] - p.r;
  el::contact_force_3d out{};
  try {
    const el::contact_motion motion{normal, slip, spin};
    if (!exact_) out = el::step_contact_3d(m, bodies.relative_radius, working(state, advance), zeta, motion);
    else {
      if (p.fresh) state[0] = exact_->acquire_3d(normal);
      out = el::step_exact_3d(m, bodies.relative_radius, *exact_, state[0], zeta, motion, !advance);
    }
  } catch (const std::exception& e) {
    error->one(FLERR, "pair_style elfric: contact of atoms {} and {}: {}", atom->tag[i], atom->tag[j], e.what());
  }
  const double approach = -(dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2]);
  const double fn = el::normal_force(m, bodies.relative_radius, zeta, out.normal, bodies.normal_mass, approach);
  const double ft[3] = {s * out.tangential[0], s * out.tangential[1], s * out.tangential[2]};  // on i
  const double f_i[3] = {fn * n[0] + ft[0], fn * n[1] + ft[1], fn * n[2] + ft[2]};
  const double nxf[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2], n[0] * ft[1] - n[1] * ft[0]};
  const double torque_i[3] = {-radius[i] * nxf[0], -radius[i] * nxf[1], -radius[i] * nxf[2]};
  const double torque_j[3] = {-radius[j] * nxf[0], -radius[j] * nxf[1], -radius[j] * nxf[2]};
  apply<3>(p, f_i, torque_i, torque_j, out.dissipation);
}

// capacity exact: the slot holds the handle of the contact's state in the rank's exact store; a
// new contact takes a virgin state, a separating one gives it back (its bands' storage is reused).
el::contact_force PairElfric::step_exact(const contact_pair& p, const el::contact_material& m, double relative_radius,
                                         double* state, double zeta, double xi_increment, bool advance) {
  try {
    if (p.fresh) state[0] = exact_->acquire();
    return el::step_exact(m, relative_radius, *exact_, state[0], zeta, xi_increment, !advance);
  } catch (const std::exception& e) {
    error->one(FLERR, "pair_style elfric: contact of atoms {} and {}: {}", atom->tag[p.i], atom->tag[p.j], e.what());
  }
  return {};
}

void PairElfric::release_exact(double* state) {
  try {
    exact_->release(state[0]);
  } catch (const std::exception& e) {
    error->one(FLERR, "pair_style elfric: {}", e.what());
  }
  state[0] = 0;
}

el::contact_report PairElfric::report_of(int i, int j, const el::contact_material& m, const double* state) {
  const double radius = bodies_of(i, j, m).relative_radius;
  try {
    if (three_d_) return exact_ ? el::report_exact_3d(*exact_, state[0]) : el::report_contact_3d(m, state);
    return exact_ ? el::report_exact(m, radius, *exact_, state[0]) : el::report_contact(m, radius, state);
  } catch (const std::exception& e) {
    error->one(FLERR, "pair_style elfric: contact of atoms {} and {}: {}", atom->tag[i], atom->tag[j], e.what());
  }
  return {};
}

// The state of contact (i, j): stored with whichever atom's list holds the pair.
const double* PairElfric::history_of(int i, int j) const {
  for (int pass = 0; pass < 2; ++pass, std::swap(i, j)) {
    if (i >= atom->nlocal) continue;
    const int* jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if ((jlist[jj] & NEIGHMASK) == j)
        return history_->firstflag[i][jj] ? &history_->firstvalue[i][state_size_ * jj] : nullptr;
  }
  return nullptr;
}

// For compute pair/local: p1 = F_x, p2 = stick level ζ*, p3 = bands, p4 = dissipation, p5 = error bound,
// p6 = the tangential elastic energy stored (2D; −1 in 3D).
double PairElfric::single(int i, int j, int itype, int jtype, double rsq, double, double, double& fforce) {
  fforce = 0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0;
  const double radsum = atom->radius[i] + atom->radius[j];
  const double* state = rsq < radsum * radsum ? history_of(i, j) : nullptr;
  if (!state) return 0;
  const el::contact_material& m = material(itype, jtype);
  const auto rep = report_of(i, j, m, state);
  svector[FX] = rep.tangential_force;
  svector[STICK_LEVEL] = rep.stick_level;
  svector[BANDS] = rep.bands;
  svector[DISSIPATION] = rep.dissipation;
  svector[ERROR_BOUND] = rep.error_bound;
  svector[STORED_ENERGY] = rep.stored_energy;
  return 0;
}

void PairElfric::write_restart_settings(FILE* fp) {
  const el::restart_stamp stamp = el::current_restart_stamp();
  fwrite(&stamp, sizeof stamp, 1, fp);
  const int settings[4] = {capacity_, dissipation_, exchange_, force_relative_};
  fwrite(settings, sizeof(int), 4, fp);
}
// A file of another build's layout would be read as garbage states: refuse it by name.
void PairElfric::read_restart_settings(FILE* fp) {
  const el::restart_stamp want = el::current_restart_stamp();
  el::restart_stamp got{};
  if (comm->me == 0) utils::sfread(FLERR, &got, sizeof got, 1, fp, nullptr, error);
  MPI_Bcast(&got, sizeof got, MPI_BYTE, 0, world);
  if (got.magic != want.magic)
    error->all(FLERR, "read_restart: the pair_style elfric data in this file predates its versioned format (or is not "
               "elfric's): its contact states cannot be read; start again from the input");
  if (got.format != want.format || got.state_layout != want.state_layout ||
      got.vector_state_layout != want.vector_state_layout || got.material_bytes != want.material_bytes)
    error->all(FLERR, "read_restart: the pair_style elfric data in this file is format {}, state layouts {} and {}, "
               "materials of {} bytes; this elfric-lammps reads format {}, layouts {} and {}, {} bytes: start again "
               "from the input", got.format, got.state_layout, got.vector_state_layout, got.material_bytes, want.format,
               want.state_layout, want.vector_state_layout, want.material_bytes);
  int settings[4];
  if (comm->me == 0) utils::sfread(FLERR, settings, sizeof(int), 4, fp, nullptr, error);
  MPI_Bcast(settings, 4, MPI_INT, 0, world);
  capacity_ = settings[0];
  dissipation_ = settings[1] != 0;
  exchange_ = settings[2] != 0;
  force_relative_ = settings[3] != 0;
}

// LAMMPS calls only write_restart/read_restart: the stamp and the settings (capacity, dissipation, exchange,
// merge) go first.
void PairElfric::write_restart(FILE* fp) {
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&material(i, j), sizeof(el::contact_material), 1, fp);
    }
}

void PairElfric::read_restart(FILE* fp) {
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      el::contact_material& m = material(i, j);
      if (comm->me == 0) utils::sfread(FLERR, &m, sizeof(el::contact_material), 1, fp, nullptr, error);
      MPI_Bcast(&m, sizeof(el::contact_material), MPI_BYTE, 0, world);
      material(j, i) = m;
    }
}
