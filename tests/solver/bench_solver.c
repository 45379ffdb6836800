/* Benchmark of the embedded CS solver: steps, rhs evaluations and CPU time per
 * test problem and tolerance.  Prints Markdown tables (used by `make bench`).
 * Build and run from the repository root:
 *   gcc -std=c99 -O2 -Ipython/landinggear/target/runtime tests/solver/bench_solver.c \
 *       python/landinggear/target/runtime/lg_solver.c -lm -o build/bench_solver
 *   build/bench_solver [repeats]  */
#include "lg_solver.h"
#include "problems.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef struct {
    const char *name;
    int nx, nz;
    lg_rhs_fn f;
    lg_ind_fn g;
    void *user;
    double x0[3];
    double t_end;
} problem;

static double MU = 1000.0;
static int n_bounce_target = 10;

/* run once; returns error vs reference (or -1 when not available) */
static double run(const problem *p, double rtol, double atol, lg_solver_stats *st, int *ok) {
    double x[3], t = 0.0, err = -1.0;
    int i, rc, dir = 0, bounces = 0;
    lg_solver *s = lg_solver_new(p->nx, p->nz, p->f, p->g, p->user, rtol, atol);
    for (i = 0; i < p->nx; i++) x[i] = p->x0[i];
    lg_solver_reset(s, 0.0, x);
    *ok = 1;
    for (;;) {
        rc = lg_solver_advance(s, p->t_end, &t, x, &dir);
        if (rc == LG_SOLVER_ERROR) { *ok = 0; break; }
        if (rc == LG_SOLVER_OK) break;
        if (dir == -1) { /* bouncing ball impact */
            x[1] = -0.8 * x[1];
            lg_solver_reset(s, t, x);
            if (++bounces == n_bounce_target) break;
        }
    }
    lg_solver_get_stats(s, st);
    lg_solver_free(s);
    if (p->f == decay_rhs) err = fabs(x[0] - exp(-t)) / exp(-t);
    else if (p->f == osc_rhs) err = fabs(x[0] - cos(t)) + fabs(x[1] + sin(t));
    else if (p->f == rober_rhs) {
        err = 0.0;
        for (i = 0; i < 3; i++) err = fmax(err, fabs(x[i] - ROBER_REF[i]) / ROBER_REF[i]);
    } else if (p->f == hyd_rhs) {
        double ex[2];
        hyd_exact(&HYD, t, ex, NULL);
        err = fmax(fabs(x[0] - ex[0]) / fabs(ex[0]), fabs(x[1] - ex[1]) / fabs(ex[1]));
    } else if (p->f == vdp_rhs) err = fabs(x[0] - VDP_REF[0]);
    else if (p->f == ball_rhs) {
        /* time of the n-th impact: t1 (1 + 2 e (1 - e^(n-1)) / (1 - e)) */
        double t1 = sqrt(2.0 / G_ACC), e = 0.8;
        double tn = t1 * (1.0 + 2.0 * e * (1.0 - pow(e, n_bounce_target - 1)) / (1.0 - e));
        err = fabs(t - tn);
    }
    return err;
}

/* the FMU pattern: reset at each communication point, advance by dt */
static double run_comm(const problem *p, double rtol, double atol, double dt, lg_solver_stats *st,
                       int *ok) {
    double x[3], t = 0.0, ex[2];
    int i, k, n = (int)(p->t_end / dt + 0.5);
    lg_solver *s = lg_solver_new(p->nx, p->nz, p->f, p->g, p->user, rtol, atol);
    for (i = 0; i < p->nx; i++) x[i] = p->x0[i];
    *ok = 1;
    for (k = 1; k <= n; k++) {
        lg_solver_reset(s, t, x);
        if (lg_solver_advance(s, k * dt, &t, x, NULL) != LG_SOLVER_OK) { *ok = 0; break; }
    }
    lg_solver_get_stats(s, st);
    lg_solver_free(s);
    if (p->f == hyd_rhs) {
        hyd_exact(&HYD, t, ex, NULL);
        return fmax(fabs(x[0] - ex[0]) / fabs(ex[0]), fabs(x[1] - ex[1]) / fabs(ex[1]));
    }
    if (p->f == vdp_rhs) return fabs(x[0] - VDP_REF[0]);
    return -1.0;
}

static double run_drop(double rtol, lg_solver_stats *st) {
    drop_mode md = {0, 0};
    double x[5], t = 0.0, err = 0.0, atol[5];
    int d[2], i, k, rc;
    lg_solver *s = lg_solver_new(5, 2, drop_rhs, drop_ind, &md, rtol, rtol);
    for (i = 0; i < 4; i++) atol[i] = rtol * 1e-2;
    atol[4] = rtol * 1e4; /* pressure nominal 1e6 Pa */
    lg_solver_set_atol_vector(s, atol);
    drop_init(x);
    lg_solver_reset(s, 0.0, x);
    for (k = 0; k < 3; k++) {
        while ((rc = lg_solver_advance(s, DROP_REF_T[k], &t, x, d)) == LG_SOLVER_ROOT) {
            for (i = 0; i < 2; i++)
                if (d[i]) drop_event(&md, i, d[i]);
            lg_solver_reset(s, t, x);
        }
        if (rc != LG_SOLVER_OK) { err = -1.0; break; }
        for (i = 0; i < 5; i++) err = fmax(err, fabs(x[i] - DROP_REF_X[k][i]) / DROP_SCALE[i]);
    }
    lg_solver_get_stats(s, st);
    lg_solver_free(s);
    return err;
}

int main(int argc, char **argv) {
    problem P[6];
    const double tols[3] = {1e-4, 1e-6, 1e-8};
    int reps = argc > 1 ? atoi(argv[1]) : 3, i, j, r;
    if (reps < 1) reps = 1;
    P[0] = (problem){"decay", 1, 0, decay_rhs, NULL, NULL, {1.0, 0, 0}, 10.0};
    P[1] = (problem){"oscillator(10 periods)", 2, 0, osc_rhs, NULL, NULL, {1.0, 0.0, 0}, 20.0 * 3.14159265358979323846};
    P[2] = (problem){"robertson(0..40)", 3, 0, rober_rhs, NULL, NULL, {1.0, 0.0, 0.0}, 40.0};
    P[3] = (problem){"hydraulic(0..5, |lam|=1e6)", 2, 0, hyd_rhs, NULL, (void *)&HYD, {0.0, 0.0, 0}, 5.0};
    P[4] = (problem){"vdp(mu=1000, 0..3000)", 2, 0, vdp_rhs, NULL, &MU, {2.0, 0.0, 0}, 3000.0};
    P[5] = (problem){"bouncing_ball(10 impacts)", 2, 1, ball_rhs, ball_ind, NULL, {1.0, 0.0, 0}, 100.0};
    printf("| problem | rtol | steps | rejected | rhs evals | jacobians | roots | error | ms/run |\n");
    printf("|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < 6; i++) {
        for (j = 0; j < 3; j++) {
            lg_solver_stats st;
            int ok = 1;
            double err = 0.0, ms;
            /* atol: scale of the smallest component of interest */
            double atol = P[i].f == rober_rhs ? tols[j] * 1e-6 : tols[j] * 1e-2;
            clock_t c0 = clock();
            for (r = 0; r < reps; r++) err = run(&P[i], tols[j], atol, &st, &ok);
            ms = 1000.0 * (double)(clock() - c0) / CLOCKS_PER_SEC / reps;
            printf("| %s | %.0e | %ld | %ld | %ld | %ld | %ld | %.2e%s | %.3f |\n", P[i].name, tols[j],
                   st.n_steps, st.n_rejected, st.n_rhs, st.n_jac, st.n_roots, err,
                   ok ? "" : " (ERROR)", ms);
        }
    }
    printf("\nCommunication steps (reset + advance per step, as fmi2DoStep does):\n\n");
    printf("| problem | rtol | comm step | comm steps | solver steps | rhs evals | error | ms/run |\n");
    printf("|---|---|---|---|---|---|---|---|\n");
    {
        const double dts[2] = {1e-3, 1e-2};
        for (i = 3; i <= 4; i++) {
            for (j = 0; j < 2; j++) {
                lg_solver_stats st;
                int ok = 1;
                double err = 0.0, ms, dt = dts[j] * (i == 4 ? 100.0 : 1.0);
                clock_t c0 = clock();
                for (r = 0; r < reps; r++) err = run_comm(&P[i], 1e-6, 1e-8, dt, &st, &ok);
                ms = 1000.0 * (double)(clock() - c0) / CLOCKS_PER_SEC / reps;
                printf("| %s | 1e-06 | %g | %ld | %ld | %ld | %.2e%s | %.3f |\n", P[i].name, dt,
                       st.n_resets, st.n_steps, st.n_rhs, err, ok ? "" : " (ERROR)", ms);
            }
        }
    }
    printf("\nToy drop test (oleo strut with oil compressibility, tyre contact and metering-pin events, 0..1 s):\n\n");
    printf("| rtol | steps | rejected | rhs evals | roots | max state err / scale | ms/run |\n");
    printf("|---|---|---|---|---|---|---|\n");
    for (j = 0; j < 3; j++) {
        double errx = 0.0, ms;
        lg_solver_stats st;
        clock_t c0 = clock();
        for (r = 0; r < reps; r++) errx = run_drop(tols[j], &st);
        ms = 1000.0 * (double)(clock() - c0) / CLOCKS_PER_SEC / reps;
        printf("| %.0e | %ld | %ld | %ld | %ld | %.2e | %.3f |\n", tols[j], st.n_steps, st.n_rejected,
               st.n_rhs, st.n_roots, errx, ms);
    }
    return 0;
}
