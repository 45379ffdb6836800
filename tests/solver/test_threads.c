/* Reentrancy: solver instances integrating at the same time in several threads
 * give bit-identical results to a sequential run (POSIX threads). */
#include "lg_solver.h"
#include "problems.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define NT 4

typedef struct {
    double mu;
    double y[2];
    int bounces;
    double t_last;
} job;

static void run_job(job *j) {
    double t, x[2] = {1.0, 0.0};
    int d, k, rc;
    lg_solver *s = lg_solver_new(2, 0, vdp_rhs, NULL, &j->mu, 1e-7, 1e-9);
    lg_solver *b = lg_solver_new(2, 1, ball_rhs, ball_ind, NULL, 1e-7, 1e-9);
#ifdef LG_USE_CVODE
    lg_solver_set_method(s, LG_SOLVER_CVODE); /* (built with CVODE: its instances) */
    lg_solver_set_method(b, LG_SOLVER_CVODE);
#endif
    j->y[0] = 2.0;
    j->y[1] = 0.0;
    lg_solver_reset(s, 0.0, j->y);
    for (k = 1; k <= 200; k++) lg_solver_advance(s, k * 0.5, &t, j->y, NULL);
    j->bounces = 0;
    lg_solver_reset(b, 0.0, x);
    while (j->bounces < 8 && (rc = lg_solver_advance(b, 10.0, &t, x, &d)) == LG_SOLVER_ROOT) {
        if (d == -1) {
            x[1] = -0.8 * x[1];
            j->bounces++;
            j->t_last = t;
            lg_solver_reset(b, t, x);
        }
    }
    lg_solver_free(s);
    lg_solver_free(b);
}

static void *thread_main(void *arg) {
    run_job((job *)arg);
    return NULL;
}

int main(void) {
    job seq[NT], par[NT];
    pthread_t th[NT];
    int i, ok = 1;
    for (i = 0; i < NT; i++) {
        memset(&seq[i], 0, sizeof seq[i]);
        seq[i].mu = 1.0 + 10.0 * i;
        par[i] = seq[i];
        run_job(&seq[i]);
    }
    for (i = 0; i < NT; i++) pthread_create(&th[i], NULL, thread_main, &par[i]);
    for (i = 0; i < NT; i++) pthread_join(th[i], NULL);
    for (i = 0; i < NT; i++)
        if (memcmp(seq[i].y, par[i].y, sizeof seq[i].y) != 0 || seq[i].t_last != par[i].t_last ||
            seq[i].bounces != 8)
            ok = 0;
    printf("threads %s %d threads, y(100) identical to sequential, 8th impact t=%.12f\n",
           ok ? "PASS" : "FAIL", NT, par[0].t_last);
    return ok ? 0 : 1;
}
