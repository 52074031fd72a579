/* ----------------------------------------------------------------------
   lammps-mca benchmark: MLUPS of fix lbe_d3q19 on a periodic N^3 box, next to a
   STREAM-like triad bandwidth measured in the same run on the same ranks.
   Cost model of the fused stream-collide step, per node update, in doubles:
   19 population reads + 19 writes + 19 write-allocate reads, density and u* written
   (4 + 4 write-allocate), coupling force read (3): 68 doubles = 544 bytes.
   The fluid step is timed three times and the fastest counts, as the best of five for the
   triad: on a shared machine the least disturbed run is the one that measures the code.
   Usage: mpirun -np P lbe_bench [N=128] [steps=20]
------------------------------------------------------------------------- */

#include "input.h"
#include "lammps.h"
#include "mca_styles.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

static double triad_bandwidth(MPI_Comm comm)
{
  // 3 arrays of 32 M doubles per rank (768 MB): far beyond any cache
  const size_t n = size_t(32) << 20;
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 0.5);
  double best = 1e30;
  for (int rep = 0; rep < 5; rep++) {
    MPI_Barrier(comm);
    const double t0 = MPI_Wtime();
    for (size_t i = 0; i < n; i++) a[i] = b[i] + 3.0 * c[i];
    const double dt = MPI_Wtime() - t0;
    double slowest = 0.0;
    MPI_Allreduce(&dt, &slowest, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (slowest < best) best = slowest;
  }
  int nprocs = 1;
  MPI_Comm_size(comm, &nprocs);
  volatile double sink = a[n / 2];
  (void)sink;
  // 2 reads + 1 write + 1 write-allocate read per element, all ranks together
  return 4.0 * sizeof(double) * n * nprocs / best;
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const int N = argc > 1 ? atoi(argv[1]) : 128;
  const int steps = argc > 2 ? atoi(argv[2]) : 20;
  const char *args[] = {"lbe_bench", "-log", "none", "-screen", "none", "-nocite"};
  auto *lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
  MCAStyles::register_all(lmp);
  const std::string n = std::to_string(N);
  for (const std::string &line :
       {std::string("units lj"), std::string("atom_style atomic"), std::string("boundary p p p"),
        "region box block 0 " + n + " 0 " + n + " 0 " + n, std::string("create_box 1 box"),
        std::string("mass 1 1.0"), std::string("timestep 1.0"),
        std::string("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1"), std::string("run 1")})
    lmp->input->one(line);
  // best of three timed runs, as for the triad below (the same rule on both sides)
  double elapsed = 1e30;
  for (int rep = 0; rep < 3; rep++) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    lmp->input->one("run " + std::to_string(steps) + " pre no post no");
    MPI_Barrier(MPI_COMM_WORLD);
    elapsed = std::min(elapsed, MPI_Wtime() - t0);
  }
  delete lmp;

  const double bandwidth = triad_bandwidth(MPI_COMM_WORLD);
  int me = 0, nprocs = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (me == 0) {
    const double mlups = double(N) * N * N * steps / elapsed / 1e6;
    const double bytes = 544.0, roofline = bandwidth / bytes / 1e6;
    printf("lbe_d3q19 %d^3 periodic, %d ranks, %d steps: %.2f MLUPS (%.2f per rank)\n", N, nprocs,
           steps, mlups, mlups / nprocs);
    printf("triad bandwidth (with write-allocate) %.2f GB/s; %g B per node update -> roofline "
           "%.1f MLUPS; fraction %.0f %%\n",
           bandwidth / 1e9, bytes, roofline, 100.0 * mlups / roofline);
  }
  MPI_Finalize();
  return 0;
}
