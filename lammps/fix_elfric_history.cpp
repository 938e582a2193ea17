// SPDX-License-Identifier: MIT
// fix elfric/history and elfric/history/exact: FixNeighHistory, and the variable-size part of exact states wherever it moves a contact's doubles off the rank.
//
// Per atom, FixNeighHistory packs its partners as [count, then per partner: tag, dnum values].
// The exact fix packs [count, then per partner: tag, the packed state] (2D: 9 + 5n doubles for a
// state of n bands, 3D: 15 + 6n; contact_model.hpp), for exchange, for newton's reverse communication of the
// ghosts' partners and for restart files; the handles themselves never leave the rank.
#include "fix_elfric_history.h"

#include <algorithm>
#include <cstring>
#include <exception>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "neigh_list.h"
#include "pair.h"

using namespace LAMMPS_NS;

namespace {
// FixNeighHistory's commflag for the reverse communication of whole partner lists
// (PERPARTNER of fix_neigh_history.cpp's mode enum DEFAULT, NPARTNER, PERPARTNER).
constexpr int kPerPartner = 2;
}  // namespace

FixElfricHistory::FixElfricHistory(LAMMPS* lmp, int narg, char** arg) : FixNeighHistory(lmp, narg, arg) {
  if (strcmp(style, "elfric/history/exact") != 0) return;
  if (dnum != 1) error->all(FLERR, "fix elfric/history/exact: {} values per contact, but holds 1 (a handle)", dnum);
  exact_ = std::make_unique<elfric::lammps::exact_store>(domain->dimension);
}

// Doubles of atom i's partner list: the count, and per partner its tag and packed state.
int FixElfricHistory::partners_size(int i) const {
  std::size_t m = 1;
  for (int k = 0; k < npartner[i]; k++) m += 1 + exact_->packed_doubles(valuepartner[i][k]);
  return static_cast<int>(m);
}

int FixElfricHistory::pack_partners(int i, double* buf) const {
  std::size_t m = 0;
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) {
    buf[m++] = static_cast<double>(partner[i][k]);
    m += exact_->pack(valuepartner[i][k], &buf[m]);
  }
  return static_cast<int>(m);
}

// Reads a partner list packed by pack_partners into atom i's: with allocate into new page
// chunks (FixNeighHistory's own unpack_exchange takes them, from a list of the tags with
// placeholder values: MyPage's header is not in liblammps-dev), else appended to the chunks
// pre_exchange sized for it. Returns the doubles read.
int FixElfricHistory::unpack_partners(int i, const double* buf, bool allocate) {
  const int count = static_cast<int>(buf[0]);
  try {
    if (allocate) {
      placeholders_.assign(1 + 2 * static_cast<std::size_t>(count), 0.0);
      placeholders_[0] = count;
      std::size_t m = 1;
      for (int k = 0; k < count; k++) {
        placeholders_[1 + 2 * k] = buf[m];
        m += 1 + exact_->packed_size(&buf[m + 1]);
      }
      FixNeighHistory::unpack_exchange(i, placeholders_.data());
      npartner[i] = 0;
    }
    std::size_t m = 1;
    for (int k = 0; k < count; k++) {
      const int slot = npartner[i]++;
      partner[i][slot] = static_cast<tagint>(buf[m++]);
      std::size_t used = 0;
      valuepartner[i][slot] = exact_->unpack(&buf[m], &used);
      m += used;
    }
    maxpartner = std::max(maxpartner, npartner[i]);
    return static_cast<int>(m);
  } catch (const std::exception& e) {
    error->one(FLERR, "fix elfric/history/exact: atom {}: {}", atom->tag[i], e.what());
  }
  return 0;
}

// After the base has gathered the partner lists: the largest atom Comm::exchange may have to send.
void FixElfricHistory::pre_exchange() {
  FixNeighHistory::pre_exchange();
  if (!exact_) return;
  int largest = 1;
  for (int i = 0; i < atom->nlocal; i++) largest = std::max(largest, partners_size(i));
  maxexchange = largest;
}

// After the base has put the partners' handles into the new lists: one state per contact.
void FixElfricHistory::post_neighbor() {
  FixNeighHistory::post_neighbor();
  if (!exact_) return;
  const NeighList* list = pair->list;
  exact_->begin_sweep();
  try {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        double& handle = firstvalue[i][jj];
        if (firstflag[i][jj] && !exact_->claim(handle)) handle = exact_->clone(handle);
      }
    }
  } catch (const std::exception& e) {
    error->one(FLERR, "fix elfric/history/exact: {}", e.what());
  }
  exact_->end_sweep();
}

int FixElfricHistory::pack_reverse_comm_size(int n, int first) {
  if (!exact_) return FixNeighHistory::pack_reverse_comm_size(n, first);
  int m = 0;
  for (int i = first; i < first + n; i++) m += partners_size(i);
  return m;
}

int FixElfricHistory::pack_reverse_comm(int n, int first, double* buf) {
  if (!exact_ || commflag != kPerPartner) return FixNeighHistory::pack_reverse_comm(n, first, buf);
  int m = 0;
  for (int i = first; i < first + n; i++) m += pack_partners(i, &buf[m]);
  return m;
}

void FixElfricHistory::unpack_reverse_comm(int n, int* list, double* buf) {
  if (!exact_ || commflag != kPerPartner) return FixNeighHistory::unpack_reverse_comm(n, list, buf);
  int m = 0;
  for (int k = 0; k < n; k++) m += unpack_partners(list[k], &buf[m], false);
}

int FixElfricHistory::pack_exchange(int i, double* buf) {
  return exact_ ? pack_partners(i, buf) : FixNeighHistory::pack_exchange(i, buf);
}

int FixElfricHistory::unpack_exchange(int nlocal, double* buf) {
  const int used = exact_ ? unpack_partners(nlocal, buf, true) : FixNeighHistory::unpack_exchange(nlocal, buf);
  if (forget_on_migration) npartner[nlocal] = 0;  // exact: the states nobody holds go at the next sweep
  return used;
}

// Restart: [size of this fix's data, then the partner list] (the first value is how other fixes skip it).
int FixElfricHistory::pack_restart(int i, double* buf) {
  if (!exact_) return FixNeighHistory::pack_restart(i, buf);
  const int m = 1 + pack_partners(i, &buf[1]);
  buf[0] = m;
  return m;
}

void FixElfricHistory::unpack_restart(int nlocal, int nth) {
  if (!exact_) return FixNeighHistory::unpack_restart(nlocal, nth);
  if (ipage_atom == nullptr) allocate_pages();  // called from add_fix, before init
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  unpack_partners(nlocal, &extra[nlocal][m + 1], true);
  maxexchange = std::max(maxexchange, partners_size(nlocal));  // setup's exchange comes before any pre_exchange
}

int FixElfricHistory::size_restart(int nlocal) {
  return exact_ ? 1 + partners_size(nlocal) : FixNeighHistory::size_restart(nlocal);
}

int FixElfricHistory::maxsize_restart() {
  if (!exact_) return FixNeighHistory::maxsize_restart();
  int largest = 2, all = 0;
  for (int i = 0; i < atom->nlocal; i++) largest = std::max(largest, size_restart(i));
  MPI_Allreduce(&largest, &all, 1, MPI_INT, MPI_MAX, world);
  return all;
}

double FixElfricHistory::memory_usage() {
  return FixNeighHistory::memory_usage() + (exact_ ? static_cast<double>(exact_->bytes()) : 0.0);
}
