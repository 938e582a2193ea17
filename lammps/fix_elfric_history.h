// SPDX-License-Identifier: MIT
// fix elfric/history: LAMMPS's neighbor-history fix holding elfric's contact states (fixed slots, or handles of exact states of variable size), with a switch to lose them on migration (the MPI test's negative control).
#pragma once
#include <memory>
#include <vector>

#include "contact_model.hpp"
#include "fix_neigh_history.h"

namespace LAMMPS_NS {

/// `fix ID all elfric/history N`: FixNeighHistory with N doubles per contact, moved with their
/// atoms between ranks (pack/unpack_exchange), through reverse communication when newton_pair is
/// on, and into restart files; elfric's fixed states are trivially copyable bytes in them.
///
/// `fix ID all elfric/history/exact 1`: one double per contact, the handle of an exact state in
/// this rank's exact_store (its size grows with the contact's bands). Wherever FixNeighHistory
/// would carry the double to another rank or a file (exchange, newton's reverse communication of
/// the ghosts' partners, restart), this fix carries the packed state after the partner's tag
/// instead, and the receiver unpacks it into a state of its own. Between two neighbor-list
/// builds a handle may sit in both atoms' partner lists (newton off copies it to the partner);
/// after a build, post_neighbor gives every live contact a state of its own (a second claim of a
/// handle clones it) and releases the states no contact holds.
///
/// With forget_on_migration the atom that arrives on a new rank drops its partners' memory: what
/// a host without the exchange would do, to show that the two-rank test can fail.
class FixElfricHistory : public FixNeighHistory {
 public:
  FixElfricHistory(LAMMPS* lmp, int narg, char** arg);
  static Fix* create(LAMMPS* lmp, int narg, char** arg) { return new FixElfricHistory(lmp, narg, arg); }
  bool forget_on_migration = false;
  /// The exact states (nullptr with fixed slots).
  elfric::lammps::exact_store* exact() noexcept { return exact_.get(); }

  void pre_exchange() override;
  void post_neighbor() override;
  int pack_reverse_comm_size(int n, int first) override;
  int pack_reverse_comm(int n, int first, double* buf) override;
  void unpack_reverse_comm(int n, int* list, double* buf) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int nlocal) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  std::unique_ptr<elfric::lammps::exact_store> exact_;  // a separate style: restart data of one kind never meets the other
  int pack_partners(int i, double* buf) const;
  int unpack_partners(int i, const double* buf, bool allocate);
  int partners_size(int i) const;
  std::vector<double> placeholders_;  // unpack_partners: the tags FixNeighHistory allocates chunks for
};

}  // namespace LAMMPS_NS
