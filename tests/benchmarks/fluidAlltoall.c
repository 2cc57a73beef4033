/* MPI_Alltoallv of 1-16 MB per pair of ranks (fluidStep.md, section 1).
   mpicc -O2 fluidAlltoall.c -o fluidAlltoall && mpirun -np 2 ./fluidAlltoall */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
int main(int argc,char**argv){MPI_Init(&argc,&argv);int r,p;MPI_Comm_rank(MPI_COMM_WORLD,&r);MPI_Comm_size(MPI_COMM_WORLD,&p);
for(long mb=1; mb<=16; mb*=2){ long n=mb*131072; double*s=malloc(n*8*p),*d=malloc(n*8*p); memset(s,1,n*8*p);memset(d,0,n*8*p);
int *sc=malloc(p*4),*so=malloc(p*4); for(int i=0;i<p;i++){sc[i]=n*8;so[i]=i*n*8;}
double best=1e9,tot=0; for(int k=0;k<30;k++){MPI_Barrier(MPI_COMM_WORLD);double t=MPI_Wtime();MPI_Alltoallv(s,sc,so,MPI_BYTE,d,sc,so,MPI_BYTE,MPI_COMM_WORLD);t=MPI_Wtime()-t; if(k>2){tot+=t; if(t<best)best=t;}}
if(!r)printf("%ld MB per pair: best %.3f ms mean %.3f ms -> %.2f GB/s per rank sent\n",mb,best*1e3,tot/27*1e3,(p-1)*n*8/best/1e9);
free(s);free(d);}
MPI_Finalize();}
