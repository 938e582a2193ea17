// SPDX-License-Identifier: MIT
// elfric-lammps: Debian's LAMMPS library plus pair_style elfric, reading an ordinary LAMMPS input (-in file or stdin).
//
// Styles are added the way LAMMPS's PLUGIN package adds them: creators in the force's pair map
// and the modify's fix map, after LAMMPS is constructed and before the input is read. `clear` rebuilds that map,
// so an input using `clear` cannot use pair_style elfric after it (docs/lammps.md).
#include <mpi.h>

#include "fix_elfric_history.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair_elfric.h"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  (*lmp->force->pair_map)["elfric"] = &LAMMPS_NS::PairElfric::create;
  (*lmp->modify->fix_map)["elfric/history"] = &LAMMPS_NS::FixElfricHistory::create;
  (*lmp->modify->fix_map)["elfric/history/exact"] = &LAMMPS_NS::FixElfricHistory::create;
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
