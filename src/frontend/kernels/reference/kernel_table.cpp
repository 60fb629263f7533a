// The set's table (frontend_kernels.hpp: KernelSet).
#include "frontend/kernels/reference/kernel_set.hpp"

#define UNO_KERNEL_STRINGIFY2(x) #x
#define UNO_KERNEL_STRINGIFY(x) UNO_KERNEL_STRINGIFY2(x)

namespace uno::frontend_kernels::UNO_KERNEL_SET {

const KernelSet kSet = {UNO_KERNEL_STRINGIFY(UNO_KERNEL_SET),
                        &sample_patch,
                        &dot3,
                        &template_rows,
                        &downsample,
                        &gradient_products,
                        &gradient_products_and_vertical,
                        &binomial_horizontal,
                        &affine_gradient,
                        &affine_hessian};

}  // namespace uno::frontend_kernels::UNO_KERNEL_SET
