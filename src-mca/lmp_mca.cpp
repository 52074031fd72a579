/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   lmp_mca: the LAMMPS executable with the lammps-mca styles registered.
   Same command line as lmp (-in, -var, -log, -screen, -echo, -sf, ...), under mpirun too.
   The styles are registered by mca_clear_hook.cpp, also after `clear`.
------------------------------------------------------------------------- */

#include "input.h"
#include "lammps.h"
#include "mca_styles.h"

#include <cstdio>
#include <mpi.h>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  auto *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  if (!MCAStyles::registered(lmp)) {
    // the post_create hook (mca_clear_hook.cpp) did not take, e.g. liblammps uses -Bsymbolic
    MCAStyles::register_all(lmp);
    if (lmp->screen) fputs("lmp_mca: WARNING: styles are lost after 'clear'\n", lmp->screen);
  }
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
