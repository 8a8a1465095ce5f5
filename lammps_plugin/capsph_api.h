/* capsph: guards for the parts of the LAMMPS C++ API that changed.
   LAMMPS_VERSION_NUMBER (yyyymmdd) is computed from version.h by CMakeLists.txt.
   24Mar2022 replaced neighbor->request() + requests[] flags by add_request(),
   and comm->forward_comm_pair/fix() (and reverse) by overloaded forward_comm(). */
#ifndef CAPSPH_API_H
#define CAPSPH_API_H

#ifndef LAMMPS_VERSION_NUMBER
#error "capsph: LAMMPS_VERSION_NUMBER must be defined (see CMakeLists.txt)"
#endif

#include "comm.h"
#include "neighbor.h"
#if LAMMPS_VERSION_NUMBER < 20220324
#include "neigh_request.h"
#endif

namespace CapsphAPI {

// default half neighbour list for a pair style
template <class P> inline void request_pair_half(P *pair, LAMMPS_NS::Neighbor *neighbor, int instance_me)
{
#if LAMMPS_VERSION_NUMBER >= 20220324
  (void) instance_me;
  neighbor->add_request(pair);
#else
  neighbor->request(pair, instance_me);
#endif
}

template <class P> inline void forward_comm_pair(P *pair, LAMMPS_NS::Comm *comm)
{
#if LAMMPS_VERSION_NUMBER >= 20220324
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

template <class P> inline void reverse_comm_pair(P *pair, LAMMPS_NS::Comm *comm)
{
#if LAMMPS_VERSION_NUMBER >= 20220324
  comm->reverse_comm(pair);
#else
  comm->reverse_comm_pair(pair);
#endif
}

// a full neighbour list, rebuilt with the pair list, for a fix
template <class F> inline void request_fix_full(F *fix, LAMMPS_NS::Neighbor *neighbor, int instance_me)
{
#if LAMMPS_VERSION_NUMBER >= 20220324
  (void) instance_me;
  neighbor->add_request(fix, LAMMPS_NS::NeighConst::REQ_FULL);
#else
  const int irequest = neighbor->request(fix, instance_me);
  neighbor->requests[irequest]->pair = 0;
  neighbor->requests[irequest]->fix = 1;
  neighbor->requests[irequest]->half = 0;
  neighbor->requests[irequest]->full = 1;
#endif
}

template <class F> inline void forward_comm_fix(F *fix, LAMMPS_NS::Comm *comm)
{
#if LAMMPS_VERSION_NUMBER >= 20220324
  comm->forward_comm(fix);
#else
  comm->forward_comm_fix(fix);
#endif
}

}    // namespace CapsphAPI

#endif
