#!/usr/bin/env python3
"""Fits the polynomials of include/brdf/Approximations.h: a Remez exchange
for 2^f on [0, 1] and log2(1 + t) on [0, 1], printing the degree, the
maximum error over 200 001 points and the coefficients. Pure Python."""
import math
from fractions import Fraction
def solve(A, b):
    n=len(A); M=[row[:]+[bb] for row,bb in zip(A,b)]
    for i in range(n):
        p=max(range(i,n),key=lambda r:abs(M[r][i])); M[i],M[p]=M[p],M[i]
        for r in range(n):
            if r!=i:
                f=M[r][i]/M[i][i]
                for c in range(i,n+1): M[r][c]-=f*M[i][c]
    return [M[i][n]/M[i][i] for i in range(n)]
def fit(fn, deg, lo=0.0, hi=1.0, iters=30):
    # Remez-like: start from Chebyshev nodes, then a few exchange steps on
    # the equioscillation condition (deg+2 points).
    n=deg+2
    xs=[ (lo+hi)/2 - (hi-lo)/2*math.cos(math.pi*i/(n-1)) for i in range(n)]
    for it in range(iters):
        A=[[Fraction(x)**k for k in range(deg+1)]+[Fraction((-1)**i)] for i,x in enumerate(xs)]
        b=[Fraction(fn(x)) for x in xs]
        sol=solve(A,b); c=[float(v) for v in sol[:-1]]
        # find extrema of error on a grid
        N=20000
        grid=[lo+(hi-lo)*j/N for j in range(N+1)]
        err=[sum(ck*x**k for k,ck in enumerate(c))-fn(x) for x in grid]
        # locate alternating extrema
        ext=[0]
        for j in range(1,N):
            if (err[j]-err[j-1])*(err[j+1]-err[j])<=0: ext.append(j)
        ext.append(N)
        # merge same-sign neighbours keeping largest
        pts=[]
        for j in ext:
            if pts and (err[pts[-1]]>=0)==(err[j]>=0):
                if abs(err[j])>abs(err[pts[-1]]): pts[-1]=j
            else: pts.append(j)
        if len(pts)<n: break
        while len(pts)>n:
            if abs(err[pts[0]])<abs(err[pts[-1]]): pts.pop(0)
            else: pts.pop()
        xs=[grid[j] for j in pts]
    N=200000
    m=max(abs(sum(ck*x**k for k,ck in enumerate(c))-fn(x)) for x in (lo+(hi-lo)*j/N for j in range(N+1)))
    return c,m
for name,fn,degs in [('exp2',lambda x:2**x,range(2,8)),('log2',lambda t:math.log2(1+t),range(2,9))]:
    for d in degs:
        c,m=fit(fn,d)
        print(name,d,'%.3g'%m,', '.join('%.17g'%v for v in c))
