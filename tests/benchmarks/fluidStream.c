/* Memory bandwidth of one core (stream triad, 3 x 128 MB); run two copies at
   once to see the two cores share it (fluidStep.md, section 1).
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
return 0;}
