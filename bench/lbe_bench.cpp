/* ----------------------------------------------------------------------
   lammps-mca benchmark: MLUPS of fix lbe_d3q19 on a periodic N^3 box, next to a
   STREAM-like triad bandwidth measured in the same run on the same ranks.
   Cost model of the fused stream-collide step of the fluid alone, per node update, in doubles:
   19 population reads, 19 population writes, density and u* written (4); the writes are
   streaming stores (no write-allocate read): 42 doubles = 336 bytes.  The triad is measured
   the same way (streaming stores: 2 reads + 1 write = 24 bytes per element).  Without
   streaming stores (not x86-64) each write also reads its line: 65 doubles = 520 bytes.
   The fluid step is timed three times and the fastest counts, as the best of five for the
   triad: on a shared machine the least disturbed run is the one that measures the code.
   Usage: mpirun -np P lbe_bench [N=128] [steps=20] [processor grid, default "* * *"]
------------------------------------------------------------------------- */

#include "input.h"
#include "lammps.h"
#include "lbe_d3q19_lattice.h"
#include "mca_styles.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

// one triad pass a = b + 3 c; streaming: with non-temporal stores (as the fluid step writes)
static void triad(double *a, const double *b, const double *c, size_t n, bool streaming)
{
#if defined(__SSE2__)
  if (streaming) {
    const __m128d three = _mm_set1_pd(3.0);
    for (size_t i = 0; i < n; i += 2)
      _mm_stream_pd(a + i, _mm_add_pd(_mm_load_pd(b + i), _mm_mul_pd(three, _mm_load_pd(c + i))));
    _mm_sfence();
    return;
  }
#endif
  for (size_t i = 0; i < n; i++) a[i] = b[i] + 3.0 * c[i];
}

// triad bandwidth of all ranks together: streaming stores (2 reads + 1 write per element),
// or ordinary stores counted with their write-allocate read (what codes without streaming
// stores move: 2 reads + 1 write + 1 read)
static double triad_bandwidth(MPI_Comm comm, bool streaming)
{
  // 3 arrays of 32 M doubles per rank (768 MB): far beyond any cache
  const size_t n = size_t(32) << 20;
  LAMMPS_NS::D3Q19::LineVector a(n, 1.0), b(n, 2.0), c(n, 0.5);
  double best = 1e30;
  for (int rep = 0; rep < 5; rep++) {
    MPI_Barrier(comm);
    const double t0 = MPI_Wtime();
    triad(a.data(), b.data(), c.data(), n, streaming);
    const double dt = MPI_Wtime() - t0;
    double slowest = 0.0;
    MPI_Allreduce(&dt, &slowest, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (slowest < best) best = slowest;
  }
  int nprocs = 1;
  MPI_Comm_size(comm, &nprocs);
  volatile double sink = a[n / 2];
  (void)sink;
  return (streaming ? 3.0 : 4.0) * sizeof(double) * n * nprocs / best;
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
        std::string("processors ") + (argc > 3 ? argv[3] : "* * *"),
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

  const bool streaming = LAMMPS_NS::D3Q19::STREAMING_STORES;
  const double bandwidth = triad_bandwidth(MPI_COMM_WORLD, streaming);
  const double bandwidth_allocate = triad_bandwidth(MPI_COMM_WORLD, false);
  int me = 0, nprocs = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (me == 0) {
    const double mlups = double(N) * N * N * steps / elapsed / 1e6;
    const double bytes = streaming ? 336.0 : 520.0, roofline = bandwidth / bytes / 1e6;
    printf("lbe_d3q19 %d^3 periodic, %d ranks, %d steps: %.2f MLUPS (%.2f per rank)\n", N, nprocs,
           steps, mlups, mlups / nprocs);
    printf("triad bandwidth (%s) %.2f GB/s; %g B per node update -> roofline "
           "%.1f MLUPS; fraction %.0f %%\n",
           streaming ? "streaming stores" : "with write-allocate", bandwidth / 1e9, bytes, roofline,
           100.0 * mlups / roofline);
    printf("triad bandwidth (with write-allocate) %.2f GB/s (ordinary stores)\n",
           bandwidth_allocate / 1e9);
  }
  MPI_Finalize();
  return 0;
}
