// SPDX-License-Identifier: MIT
// pair_style elfric: granular contact of equal discs or spheres (or one and a frozen rigid plane atom), Hertz normal force (optionally Tsuji-damped for a restitution e) or a Winkler foundation on the paraboloid gap and elfric's tangential memory (2D: exact, scalar; 3D: the two-component engine in a frame that turns with the pair).
#pragma once
#include <vector>

#include "contact_model.hpp"
#include "pair.h"

namespace LAMMPS_NS {

class FixElfricHistory;

class PairElfric : public Pair {
 public:
  explicit PairElfric(LAMMPS* lmp);
  ~PairElfric() override;
  static Pair* create(LAMMPS* lmp) { return new PairElfric(lmp); }

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  double single(int i, int j, int itype, int jtype, double rsq, double factor_coul, double factor_lj,
                double& fforce) override;
  void write_restart(FILE* fp) override;
  void read_restart(FILE* fp) override;
  void write_restart_settings(FILE* fp) override;
  void read_restart_settings(FILE* fp) override;
  void reset_dt() override;
  // A contact's state is the same object from both atoms (2D: symmetric under i <-> j; 3D: kept
  // from the atom of the lower ID): the partner keeps the same bytes.
  void transfer_history(double* source, double* target) override;
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;

 private:
  struct coeff_options {
    double kappa = 0;        // 0: from the materials
    double restitution = 1;  // 1: no damping
    bool clip_tension = false;
    int plane = 0;  // the type whose atoms are rigid planes (0: none)
  };
  coeff_options coeff_keywords(int narg, char** arg);
  struct contact_bodies {
    double relative_radius, normal_mass;
  };
  contact_bodies bodies_of(int i, int j, const elfric::lammps::contact_material& m) const;
  void check_planes();
  struct contact_pair {
    int i, j;
    double r;
    const double* del;  // x_i − x_j
    bool fresh;         // not touching at the last step: a virgin state
  };
  void contact_2d(const contact_pair& p, const elfric::lammps::contact_material& m, double* state, bool advance);
  void contact_3d(const contact_pair& p, const elfric::lammps::contact_material& m, double* state, bool advance);
  double* working(double* state, bool advance);
  elfric::lammps::contact_force step_exact(const contact_pair& p, const elfric::lammps::contact_material& m,
                                           double relative_radius, double* state, double zeta, double xi_increment,
                                           bool advance);
  void release_exact(double* state);
  elfric::lammps::contact_report report_of(int i, int j, const elfric::lammps::contact_material& m, const double* state);
  template <int Dim>  // 2: forces in xy, torques about z; 3: all components (fixed at compile time: the 2D step is hot)
  void apply(const contact_pair& p, const double* f_i, const double* torque_i, const double* torque_j,
             double dissipation);
  void allocate();
  const double* history_of(int i, int j) const;

  int capacity_ = 16;
  bool three_d_ = false;  // dimension 3: the two-component engine
  int state_size_ = 0;  // doubles per contact in the history fix
  double dt_ = 0;
  std::vector<elfric::lammps::contact_material> materials_;  // (ntypes+1)², by type pair
  std::vector<double> scratch_;                              // setup forces leave the memory alone
  FixElfricHistory* history_ = nullptr;
  elfric::lammps::exact_store* exact_ = nullptr;  // capacity exact: the history fix's states
  bool exchange_ = true;         // false: migrating atoms lose their contacts' memory (negative control)
  bool force_relative_ = false;  // merge force_relative (2D fixed capacities)
  bool dissipation_ = true;      // track the friction work (compute pair, compute pair/local p4)
  elfric::lammps::contact_material& material(int i, int j);
};

}  // namespace LAMMPS_NS
