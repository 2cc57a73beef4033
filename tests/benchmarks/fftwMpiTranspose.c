// SPDX-License-Identifier: GPL-3.0-or-later
/* The slab -> column exchange of poissonFFT (src/fftPoisson) against
   FFTW-MPI's distributed transpose (fftw_mpi_plan_many_transpose), on the
   same data: the spectrum of Ny x-z planes, Ny rows of C = Nz (Nx/2 + 1)
   complex values, distributed by rows (y-slabs), to be distributed by
   wavenumbers (columns) with all Ny rows.

   ours: per destination a contiguous run of each row packed, one
         MPI_Alltoallv, unpacked to rows x local columns (columns fastest,
         the layout the tridiagonal sweeps use);
   fftw: FFTW-MPI's transpose planned with FFTW_MEASURE (it picks its own
         schedule); its output is local columns x rows (rows fastest).

   Both are checked to move every value to the same place.  Prints one line
   per method: median and best time per exchange over the repetitions.

   Usage: mpirun -np P fftwMpiTranspose Nx Ny Nz repetitions
   (built by fluid_fftw_mpi.py: mpicc -O2 ... -lfftw3_mpi -lfftw3) */

#include <fftw3-mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cmp(const void* a, const void* b)
{
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

static double value(ptrdiff_t j, ptrdiff_t s)
{
    return (double)(j*7919 + s % 104729);
}

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    fftw_mpi_init();
    int me, P;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &P);
    if (argc != 5)
    {
        if (!me) fprintf(stderr, "usage: fftwMpiTranspose Nx Ny Nz repetitions\n");
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    const ptrdiff_t Nx = atol(argv[1]), Ny = atol(argv[2]), Nz = atol(argv[3]);
    const int reps = atoi(argv[4]);
    const ptrdiff_t C = Nz*(Nx/2 + 1);

    /* FFTW's block distribution of rows and columns (used by both) */
    ptrdiff_t nRows, row0, nCols, col0;
    const ptrdiff_t nAlloc = fftw_mpi_local_size_many_transposed
    (
        2, (ptrdiff_t[]){Ny, C}, 2, FFTW_MPI_DEFAULT_BLOCK,
        FFTW_MPI_DEFAULT_BLOCK, MPI_COMM_WORLD, &nRows, &row0, &nCols, &col0
    );
    ptrdiff_t* rows0 = malloc((P + 1)*sizeof(ptrdiff_t));
    ptrdiff_t* cols0 = malloc((P + 1)*sizeof(ptrdiff_t));
    MPI_Allgather(&row0, 1, MPI_AINT, rows0, 1, MPI_AINT, MPI_COMM_WORLD);
    MPI_Allgather(&col0, 1, MPI_AINT, cols0, 1, MPI_AINT, MPI_COMM_WORLD);
    rows0[P] = Ny;
    cols0[P] = C;
    for (int p = P - 1; p >= 0; --p)
    {
        /* ranks without rows or columns report 0: take the next start */
        if (rows0[p] > rows0[p + 1] || (p && rows0[p] == 0)) rows0[p] = rows0[p + 1];
        if (cols0[p] > cols0[p + 1] || (p && cols0[p] == 0)) cols0[p] = cols0[p + 1];
    }

    double* in = fftw_alloc_real(nAlloc > 1 ? nAlloc : 2);
    double* out = fftw_alloc_real(nAlloc > 1 ? nAlloc : 2);
    double* cols = fftw_alloc_real(2*Ny*(nCols > 0 ? nCols : 1));
    double* sendBuf = fftw_alloc_real(2*nRows*C + 2);
    double* recvBuf = fftw_alloc_real(2*Ny*(nCols > 0 ? nCols : 1) + 2);
    int *sc = malloc(P*sizeof(int)), *so = malloc(P*sizeof(int));
    int *rc = malloc(P*sizeof(int)), *ro = malloc(P*sizeof(int));

    fftw_plan plan = fftw_mpi_plan_many_transpose
    (
        Ny, C, 2, FFTW_MPI_DEFAULT_BLOCK, FFTW_MPI_DEFAULT_BLOCK,
        in, out, MPI_COMM_WORLD, FFTW_MEASURE
    );
    if (!plan) MPI_Abort(MPI_COMM_WORLD, 2);

    double* tOurs = malloc(reps*sizeof(double));
    double* tFftw = malloc(reps*sizeof(double));
    long bad = 0;
    for (int r = 0; r < reps; ++r)
    {
        /* ours */
        for (ptrdiff_t j = 0; j < nRows; ++j)
            for (ptrdiff_t s = 0; s < C; ++s)
            {
                in[2*(j*C + s)] = value(row0 + j, s);
                in[2*(j*C + s) + 1] = -value(row0 + j, s);
            }
        MPI_Barrier(MPI_COMM_WORLD);
        double t = MPI_Wtime();
        {
            int n = 0;
            for (int q = 0; q < P; ++q)
            {
                const ptrdiff_t c0 = cols0[q], c1 = cols0[q + 1];
                so[q] = n*sizeof(double);
                for (ptrdiff_t j = 0; j < nRows; ++j)
                {
                    memcpy(sendBuf + n, in + 2*(j*C + c0), 2*(c1 - c0)*sizeof(double));
                    n += 2*(c1 - c0);
                }
                sc[q] = n*sizeof(double) - so[q];
            }
            n = 0;
            for (int p = 0; p < P; ++p)
            {
                ro[p] = n*sizeof(double);
                n += 2*(rows0[p + 1] - rows0[p])*nCols;
                rc[p] = n*sizeof(double) - ro[p];
            }
            MPI_Alltoallv(sendBuf, sc, so, MPI_BYTE, recvBuf, rc, ro, MPI_BYTE, MPI_COMM_WORLD);
            const double* b = recvBuf;
            for (int p = 0; p < P; ++p)
                for (ptrdiff_t j = rows0[p]; j < rows0[p + 1]; ++j)
                {
                    memcpy(cols + 2*j*nCols, b, 2*nCols*sizeof(double));
                    b += 2*nCols;
                }
        }
        tOurs[r] = MPI_Wtime() - t;

        /* FFTW-MPI (the plan may overwrite in: refill it) */
        for (ptrdiff_t j = 0; j < nRows; ++j)
            for (ptrdiff_t s = 0; s < C; ++s)
            {
                in[2*(j*C + s)] = value(row0 + j, s);
                in[2*(j*C + s) + 1] = -value(row0 + j, s);
            }
        MPI_Barrier(MPI_COMM_WORLD);
        t = MPI_Wtime();
        fftw_execute(plan);
        tFftw[r] = MPI_Wtime() - t;

        for (ptrdiff_t s = 0; s < nCols; ++s)
            for (ptrdiff_t j = 0; j < Ny; ++j)
            {
                const double v = value(j, col0 + s);
                bad += out[2*(s*Ny + j)] != v || out[2*(s*Ny + j) + 1] != -v;
                bad += cols[2*(j*nCols + s)] != v || cols[2*(j*nCols + s) + 1] != -v;
            }
    }

    /* the slowest rank's time of each repetition */
    MPI_Allreduce(MPI_IN_PLACE, tOurs, reps, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, tFftw, reps, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    qsort(tOurs, reps, sizeof(double), cmp);
    qsort(tFftw, reps, sizeof(double), cmp);
    if (!me)
    {
        printf("grid %td %td %td ranks %d bytes per rank %td misplaced %ld\n",
               Nx, Ny, Nz, P, (ptrdiff_t)(16*nRows*C), bad);
        printf("method ours median %.6e best %.6e s\n", tOurs[reps/2], tOurs[0]);
        printf("method fftw median %.6e best %.6e s\n", tFftw[reps/2], tFftw[0]);
    }
    fftw_destroy_plan(plan);
    fftw_mpi_cleanup();
    MPI_Finalize();
    return bad != 0;
}
