/* The SPH sums of seed eq. 4 over a cell list: the values of owned and ghost particles gathered in cell order,
   the pair interactions of sph_iact.h visited once per pair, one instantiation of the pair loop per variant. */
#ifndef SPHWAVE_RATES_H
#define SPHWAVE_RATES_H
#include "sph_params.h"
#include "sph_parallel.h"
#include "sph_pairloop.h"
#include "sph_iact.h"
#include "sph_frame.h"

/* Per cell-list slot: what the sums read and what they accumulate. */
typedef struct {
  PetscInt   cap, Lcap;
  void      *mem; /* part and rate in one allocation, part on a 64-byte boundary */
  SPHPart   *part;
  SPHRate   *rate;
  PetscReal *L; /* kernel gradient correction, Lxx Lxy Lyy per slot, then the kernel sums (only with -sph_kgc) */
  PetscInt   Wcap;
  PetscReal *wall; /* wall extrapolation: the density per slot (-sph_wall adami) */
  PetscInt   Scap;
  PetscReal *shift; /* particle shifting's sums, SPH_SHIFT_SUMS per slot (sph_shift.h; only with -sph_shift) */
  /* the reproducible mode (-sph_reproducible): global id per slot and one particle's sorted neighbours */
  PetscBool     ordered;
  PetscInt64   *gid;
  SPHNeighbour *nbr;
  PetscInt      nbrcap;
} SPHSlots;

PetscErrorCode SPHSlotsDestroy(SPHSlots *S);
/* Copies velocity, density, mass and kind of every slot's particle (owned from own, ghosts from ghost), and with
   S->ordered its global id (the ghosts must carry SPH_FIELD_ORDER). With S->ordered every sum below is taken
   one-sided in ascending global id. */
PetscErrorCode SPHSlotsGather(SPHSlots *S, const CellList *cl, const ParticleView *own, const ParticleView *ghost);
/* The same particles in the same slots (the pair list serves: CellListRefresh): only their velocity and density,
   since mass, kind and id stay. */
void SPHSlotsRefresh(SPHSlots *S, const CellList *cl, const ParticleView *own, const ParticleView *ghost);
/* Wall extrapolation (-sph_wall adami): the density of every owned boundary slot from the pressure of the fluid
   around it (sph_iact_wall: over the wall pairs' list where CellListBuildWallPairs made one, else over the cells
   with its sums held in the slots' rates, which SPHComputeRates zeroes after), into S->wall at each owned boundary
   slot (its other entries are not read); after the ghosts' values come from their owners (HaloUpdateSlots, 1
   value), SPHWallApply sets them in every boundary slot. The body force of the extrapolation is f, or where fw is
   given fw[2 q] for the owned particle q: f less a moving wall's own acceleration (the turning frame's terms). */
PetscErrorCode SPHComputeWallDensity(SPHSlots *S, const CellList *cl, const SPHParams *par, const PetscReal f[2],
                                     const PetscReal *fw);
void           SPHWallApply(SPHSlots *S, const CellList *cl);
/* Kernel gradient correction L of the owned slots (-sph_kgc); ghosts' L must come from their owners
   (HaloUpdateSlots) before SPHComputeRates. */
PetscErrorCode SPHComputeCorrection(SPHSlots *S, const CellList *cl, const SPHParams *par);
/* The particle-shifting sums (sph_iact_shift) of every owned fluid slot into S->shift, SPH_SHIFT_SUMS per slot, from
   the slots' positions and densities as the last evaluation left them (its ghosts included): no halo exchange of its
   own. */
PetscErrorCode SPHComputeShift(SPHSlots *S, const CellList *cl, const SPHParams *par);
/* Pressure of every slot from the equation of state, then the rates: complete for owned slots (pressure and
   viscous parts, no body force; f only enters the hydrostatic part of the diffusion). */
PetscErrorCode SPHComputeRates(SPHSlots *S, const CellList *cl, const SPHParams *par, const PetscReal f[2]);
/* F_i of eq. 4 on the owned fluid particles' rates: the body force f per unit mass and, in a turning frame (st not
   NULL), its Euler, centrifugal and Coriolis terms (sph_frame.h). */
void SPHAddBodyForces(SPHSlots *S, const CellList *cl, const PetscReal f[2], const SPHFrameState *st);
/* The pairs the sums' loop tests on this rank (candidates) and those within the support 2h (pairs of two boundary
   particles are never tested), for the benchmarks. */
void SPHPairCounts(const CellList *cl, PetscReal h, PetscInt64 *candidates, PetscInt64 *within);
/* Which loop SPHComputeRates runs with these parameters: "vector4" (the pair list four pairs at a time,
   sph_iact4.h), "listed" (the pair list, one pair at a time), "cells" (-sph_list_skin 0) or "ordered"
   (-sph_reproducible). */
const char *SPHRatesLoop(const SPHParams *par);
/* The constants of the pair sums for these parameters and body force. */
void SPHIactConstsSet(const SPHParams *par, const PetscReal f[2], SPHIactConsts *k);
#endif
