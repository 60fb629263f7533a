// The functions of one kernel set (see frontend_kernels.hpp for what each
// computes); included inside each set's namespace.
void sample_patch(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                  std::int16_t* out);
Dot3 dot3(const std::int16_t* a, const std::int16_t* b, const std::int16_t* c, const std::int16_t* s, int n);
void template_rows(const std::int16_t* ext, int ext_stride, const std::int16_t* keep, int side, int stride,
                   std::int16_t* t, std::int16_t* gx, std::int16_t* gy);
void downsample(const ImageView& src, const ImageView& dst, std::uint8_t* dst_pixels, std::uint16_t* row_sums);
void gradient_products(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below, int begin,
                       int end, std::int32_t* xx, std::int32_t* xy, std::int32_t* yy);
void gradient_products_and_vertical(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                                    int begin, int end, std::int32_t* xx, std::int32_t* xy, std::int32_t* yy,
                                    const std::int32_t* xx0, const std::int32_t* xx1, const std::int32_t* xx2,
                                    const std::int32_t* xx3, const std::int32_t* yy0, const std::int32_t* yy1,
                                    const std::int32_t* yy2, const std::int32_t* yy3,
                                    std::int32_t* col_xx, std::int32_t* col_yy);
void binomial_horizontal(const std::int32_t* cxx, const std::int32_t* cyy, int begin, int end, std::int32_t* sxx,
                         std::int32_t* syy, std::int32_t* bound);
void affine_gradient(const ImageView& image, const AffineTemplateView& t, const AffineWarp& w, double offset,
                     double* g);
void affine_hessian(const AffineTemplateView& t, double* h);
extern const KernelSet kSet;
