// SPDX-License-Identifier: GPL-3.0-or-later
/* What two cores share (fluid_scaling.py runs it): the memory bandwidth of one core (stream
   triad, 3 x 128 MB), the latency of dependent loads scattered over 256 MiB
   (4 KiB pages: TLB misses and page walks, as in a stencil over a grid of
   many GiB), and a chain of multiply-adds that touches no memory.  Run two
   copies at once to see how each scales.
   gcc -O3 fluidStream.c -o fluidStream && ./fluidStream; (./fluidStream & ./fluidStream; wait) */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec+1e-9*t.tv_nsec;}
int main(){ long n=1<<24; double *a=malloc(n*8),*b=malloc(n*8),*c=malloc(n*8);
for(long i=0;i<n;i++){a[i]=1;b[i]=2;c[i]=3;}
double best=1e9; for(int r=0;r<10;r++){double t=now(); for(long i=0;i<n;i++) a[i]=b[i]+1.5*c[i]; t=now()-t; if(t<best)best=t;}
printf("triad %.1f GB/s (3 arrays x %ld MB)\n", 3*n*8/best/1e9, n*8>>20);
best=1e9; for(int r=0;r<10;r++){double t=now(); double s=0; for(long i=0;i<n;i++) s+=b[i]; t=now()-t; if(t<best)best=t; if(s<0)printf("x");}
printf("read %.1f GB/s\n", n*8/best/1e9);
free(a); free(b); free(c);
/* one random cycle over m slots (Sattolo), followed for k loads */
long m=1L<<25, k=1L<<23; long *next=malloc(m*sizeof(long)); unsigned long x=88172645463325252UL;
for(long i=0;i<m;i++) next[i]=i;
for(long i=m-1;i>0;i--){x^=x<<13;x^=x>>7;x^=x<<17; long j=x%i; long t=next[i];next[i]=next[j];next[j]=t;}
double t=now(); long p=0; for(long i=0;i<k;i++) p=next[p]; t=now()-t;
printf("latency %.1f ns per dependent load (256 MiB, end %ld)\n", t/k*1e9, p%2);
free(next);
double v[8]={1,1.1,1.2,1.3,1.4,1.5,1.6,1.7}; t=now();
for(long i=0;i<100000000L;i++) for(int j=0;j<8;j++) v[j]=v[j]*0.9999999+1e-7;
t=now()-t; double s=0; for(int j=0;j<8;j++) s+=v[j];
printf("compute %.3f s for 8e8 multiply-adds (%g)\n", t, s);
return 0;}
