/* fast_ops.h - optimised serial N_Vector and sparse-matrix operations (fast_ops.c). Internal. */
#ifndef TB_FAST_OPS_H
#define TB_FAST_OPS_H

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

/* Replace the hot operations of v (of A) by ones compiled with the
 * project's flags: the same arithmetic, bit for bit. Clones inherit them. */
void tb_fast_nvector_ops(N_Vector v);
void tb_fast_sparse_ops(SUNMatrix A);

#endif
