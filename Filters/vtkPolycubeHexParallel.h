/**
 * @file vtkPolycubeHexParallel.h
 * @brief The PolycubeHex filters on several MPI ranks (ParaView's pvserver, `mpiexec pvbatch`): the whole
 * surface on the first rank, empty outputs on the others.
 *
 * Every stage of the method needs the whole closed surface (a skeleton, a segmentation, a polycube and a grid of a
 * piece are not pieces of the whole's), so each filter's RequestData first calls GatherOnFirstRank on each input.
 * Every rank sends its piece to rank 0 — a collective call, so it comes before any check that could return early,
 * and every rank makes it once per input. Rank 0 computes on what it gets; the other ranks leave their outputs
 * empty and report nothing.
 *
 * The pieces are put together losslessly. A surface held by one rank (read on rank 0, or a filter's output) is used
 * as it is, which is the serial run's input. Several pieces (partitioned data, vtkRedistributeDataSetFilter
 * followed by vtkDataSetSurfaceFilter) are appended without their ghost cells; when they carry global ids
 * (vtkGenerateGlobalIds; vtkRedistributeDataSetFilter adds cell ids), cells are put back in the order of their
 * global ids and points are merged by global id and ordered by it, so that the surface is the undistributed one and
 * the result the serial one, bit for bit. Without global point ids, the points the pieces share are merged by the
 * input check (identical coordinates, with its warning).
 */
#ifndef vtkPolycubeHexParallel_h
#define vtkPolycubeHexParallel_h

#include <vtkSmartPointer.h>

class vtkMultiProcessController;
class vtkPolyData;

namespace polycubehex
{

/**
 * The surface to compute on: `input` itself in a serial run (`controller` null or of one process); on rank 0 of
 * several, every rank's piece put together (`input` may be null or empty on any rank); nullptr on the other ranks,
 * whose filter then returns 1 with empty outputs.
 */
vtkSmartPointer<vtkPolyData> GatherOnFirstRank(vtkMultiProcessController* controller, vtkPolyData* input);

} // namespace polycubehex

#endif
