#pragma once
// The communicator of the study's messages (a duplicate of MPI_COMM_WORLD made by MpiSession);
// MPI_COMM_NULL outside a job. Only the MPI sources include this header.
#include <mpi.h>

namespace usv {

MPI_Comm study_communicator();

}  // namespace usv
