/* test_kernels_eos.c -- unit tests of the pure cores of src_c: the four
 * kernels (spec algorithm.md 3) and the Tait EoS (4), against closed forms
 * evaluated independently in double precision:
 *  - W(q) against the textbook normalised formulas (the Wendland constant
 *    0.557 instead of 7/(4 pi) is the legacy's, so its W is 0.557/0.5570423
 *    of the exact one);
 *  - the gradient F*(dx, dz) against a central difference of W;
 *  - the integral of W over the plane (1 for cubic and quadratic,
 *    0.557/(7/(4 pi)) for Wendland, 1 - e^-4 for the Gaussian cut at q = 2);
 *  - p(rho0) = 0, c(rho0) = c0, p = B((rho/rho0)^7 - 1) and the integer
 *    power's multiplication order (y*y^2)*y^4. */
#include <math.h>
#include <string.h>

#include "eos_tait_2d.h"
#include "fortran_math.h"
#include "kernel_cubic_2d.h"
#include "kernel_gaussian_2d.h"
#include "kernel_quadratic_2d.h"
#include "kernel_wendland5_2d.h"
#include "sph_state.h"
#include "unit.h"

typedef void (*kernel_fn)(const struct sph_state *, xz_t, xz_t, float,
                          float *, float *, float *);

static struct sph_scalars sc;
static struct sph_state st;

/* the constants getdata_2d sets, for smoothing length h (17.1) */
static void setup(float h)
{
    memset(&sc, 0, sizeof sc);
    memset(&st, 0, sizeof st);
    st.ii = &sc.ii;
    st.ir = &sc.ir;
    st.ci = &sc.ci;
    st.cr = &sc.cr;
    struct sph_const_r *cr = st.cr;
    float pi = 4.0f * atanf(1.0f);
    sc.ir.h = h;
    cr->hh = h * h;
    cr->a1 = 1.0f / pi;
    cr->a2 = cr->a1 / (h * h); /* Gaussian uses a1 = 1/pi */
    cr->f1 = -2.0f * (cr->a1 / (h * h * h));
    cr->Awen = 0.557f / cr->hh;
    cr->Bwen = -2.7852f / (cr->hh * h);
}

static double exact_w(int k, double q, double h)
{
    double pi = acos(-1.0);
    switch (k) {
    case 1:
        return exp(-q * q) / (pi * h * h);
    case 2:
        return 3.0 / (2.0 * pi * h * h) * (q * q / 4.0 - q + 1.0);
    case 3:
        return 10.0 / (7.0 * pi * h * h) *
               (q <= 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q
                       : 0.25 * pow(2 - q, 3));
    default:
        return 0.557 / (h * h) * (2 * q + 1) * pow(1 - q / 2, 4);
    }
}

static void set_kernel_constants(int k, float h)
{
    setup(h);
    struct sph_const_r *cr = st.cr;
    float pi = 4.0f * atanf(1.0f);
    if (k == 2 || k == 3) {
        cr->a1 = 10.0f / (pi * 7.0f);
        cr->a2 = cr->a1 / cr->hh;
        cr->aa = cr->a1 / (cr->hh * h);
        cr->b1 = 21.0f * cr->a2 / 20.0f;
        cr->e1 = 21.0f * cr->aa / 20.0f;
        cr->a24 = 0.25f * cr->a2;
        cr->c1 = -3.0f * cr->aa;
        cr->d1 = 9.0f * cr->aa / 4.0f;
        cr->c2 = -(3.0f * cr->aa / 4.0f);
    }
}

static void test_kernel(const char *name, int k, kernel_fn fn)
{
    const float h = 0.039f;
    set_kernel_constants(k, h);
    char label[96];
    double worst = 0, worst_grad = 0;
    for (int n = 1; n < 200; n++) {
        double q = 2.0 * n / 200.0;
        xz_t dxv = (xz_t)(0.6 * q * h), dzv = (xz_t)(0.8 * q * h);
        float rr2 = (float)(dxv * dxv + dzv * dzv);
        float frx, frz, w;
        fn(&st, dxv, dzv, rr2, &frx, &frz, &w);
        double qq = sqrt((double)rr2) / h;
        double we = exact_w(k, qq, h);
        double rel = fabs(w - we) / (exact_w(k, 0, h));
        if (rel > worst)
            worst = rel;
        /* dW/dr by central difference of the exact form */
        double d = 1e-6, r = qq * h;
        double dwdr = (exact_w(k, (r + d) / h, h) - exact_w(k, (r - d) / h, h)) /
                      (2 * d);
        double fr = (frx * (double)dxv + frz * (double)dzv) / r; /* F r */
        double scale = fabs(exact_w(k, 0, h)) / h;
        double e = fabs(fr - (k == 5 ? dwdr * 2.7852 / (5 * 0.557) : dwdr)) / scale;
        if (e > worst_grad)
            worst_grad = e;
    }
    snprintf(label, sizeof label, "%s W(q) vs closed form (max rel err)", name);
    check_close(label, worst, 0, 1e-5);
    snprintf(label, sizeof label, "%s grad W vs dW/dr (max rel err)", name);
    check_close(label, worst_grad, 0, 1e-4);

    /* integral of W over the plane (midpoint rule in r, double) */
    double integral = 0, pi = acos(-1.0);
    int nr = 20000;
    for (int n = 0; n < nr; n++) {
        double r = (n + 0.5) * 2.0 * h / nr;
        xz_t dxv = (xz_t)r;
        float rr2 = (float)(dxv * dxv), frx, frz, w;
        fn(&st, dxv, 0, rr2, &frx, &frz, &w);
        integral += w * 2 * pi * r * (2.0 * h / nr);
    }
    double want = k == 1 ? 1 - exp(-4.0) : (k == 5 ? 0.557 / (7 / (4 * pi)) : 1);
    snprintf(label, sizeof label, "%s integral of W", name);
    check_close(label, integral, want, 2e-5);
}

static void test_eos(void)
{
    memset(&sc, 0, sizeof sc);
    st.ii = &sc.ii;
    st.ir = &sc.ir;
    st.ci = &sc.ci;
    st.cr = &sc.cr;
    sc.ir.rho0 = 1000.0f;
    sc.ir.B = 280285.719f;
    sc.ci.i_gamma = 7;
    sc.cr.cs0 = sqrtf(7.0f * sc.ir.B / sc.ir.rho0);
    float p, c;
    eos_tait_2d(&st, 1000.0f, &p, &c);
    check_true("EoS p(rho0) = 0 exactly", p == 0.0f, "p(rho0) != 0");
    check_true("EoS c(rho0) = c0 exactly", c == sc.cr.cs0, "c(rho0) != c0");
    double worst = 0;
    float prev = -1e30f;
    int monotone = 1;
    for (int n = 0; n <= 100; n++) {
        float rho = 990.0f + 0.2f * (float)n;
        eos_tait_2d(&st, rho, &p, &c);
        double pe = 280285.719 * (pow(rho / 1000.0, 7) - 1);
        double e = fabs(p - pe) / 280285.719;
        if (e > worst)
            worst = e;
        if (p <= prev)
            monotone = 0;
        prev = p;
    }
    check_close("EoS p vs B((rho/rho0)^7 - 1) (rel to B)", worst, 0, 1e-6);
    check_true("EoS p increases with rho", monotone, "not monotone");
    float y = 1.0096416f;
    float want = (y * (y * y)) * ((y * y) * (y * y));
    check_true("integer power y^7 = (y y^2) y^4 bit for bit",
               fort_powi(y, 7) == want, "different multiplication order");
    check_true("NINT rounds halves away from zero",
               fort_nint(2.5f) == 3 && fort_nint(-2.5f) == -3 &&
                   fort_nint(2.4999998f) == 2,
               "wrong rounding");
}

int main(void)
{
    test_kernel("gaussian", 1, kernel_gaussian_2d);
    test_kernel("quadratic", 2, kernel_quadratic_2d);
    test_kernel("cubic", 3, kernel_cubic_2d);
    test_kernel("wendland", 5, kernel_wendland5_2d);
    test_eos();
    return unit_failures;
}
