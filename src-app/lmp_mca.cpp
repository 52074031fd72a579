/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   lmp_mca: the LAMMPS executable with the lammps-mca styles registered.
   Same command line as lmp (-in, -var, -log, -screen, -echo, -sf, ...), under mpirun too.
   The styles are registered by mca_clear_hook.cpp, also after `clear`.
------------------------------------------------------------------------- */

#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "mca_styles.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace {
// -h / -help: the package's styles, before LAMMPS's own help (which then exits)
void print_package_styles(int argc, char **argv)
{
  bool help = false;
  for (int i = 1; i < argc; i++)
    if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "-help") == 0) help = true;
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (!help || me != 0) return;
  printf("\nlammps-mca styles (registered by lmp_mca, and by the plugin mcaplugin.so):\n");
  for (const MCAStyles::Entry *e = MCAStyles::entries(); e->name; e++)
    printf("  %-8s %-20s %s\n", e->kind, e->name, e->info);
  printf("\n");
  fflush(stdout);
}
}    // namespace

/* ---------------------------------------------------------------------- */

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  print_package_styles(argc, argv);
  // LAMMPS 2025 always reports errors by exception (2021 without LAMMPS_EXCEPTIONS exits or
  // aborts inside Error): end as LAMMPS's own main() does, exit code 1 either way
  try {
    auto *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
    if (!MCAStyles::registered(lmp)) {
      // the post_create hook (mca_clear_hook.cpp) did not take, e.g. liblammps uses -Bsymbolic
      MCAStyles::register_all(lmp);
      if (lmp->screen) fputs("lmp_mca: WARNING: styles are lost after 'clear'\n", lmp->screen);
    }
    lmp->input->file();
    delete lmp;
  } catch (LAMMPSAbortException &) {
    MPI_Abort(MPI_COMM_WORLD, 1);    // Error::one(): a single rank failed
  } catch (LAMMPSException &) {
    MPI_Barrier(MPI_COMM_WORLD);    // Error::all(): every rank is here
    MPI_Finalize();
    exit(1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
