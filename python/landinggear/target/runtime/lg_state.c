/*
 * lg_state.c -- FMU state of the LandingGear FMU runtime (see lg_runtime.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lg_runtime.h"

/* ---- FMU state: get / set / free / serialize ------------------------------------------------
 *
 * An FMUstate is one allocation: a small box followed by the serialized image of the instance,
 * so serializing is a copy and deserializing a check plus a copy.  Image (native byte order):
 *   header  magic "LGFMI2S", format version, byte-order mark, total size, fingerprint of the
 *           model structure (FNV-1a of name, sizes, variable and relation tables), the sizes,
 *           FMU type (ME/CS), model name, size of the solver snapshot;
 *   body    mode and flags (dirty, terminate, error, stop_defined, nclk_active, init_mode,
 *           need_reset, refresh_in_rows, event_pending of FMI 3.0 CS event mode), t, next time event, rtol, tstop, clk_last[LG_MAX_CLOCKS], Y (states, algebraics,
 *           inputs), P (parameters, discrete variables, pre() snapshots, relation memories, clock
 *           activations), the indicator tracking z, zpre, zscale, zlast, zcross, zeno;
 *   solver  for Co-Simulation after initialization: the embedded solver's snapshot
 *           (lg_solver_state_get; Rosenbrock: front, dense output of the last step, step-size
 *           controller, indicator references; CVODE: its last restart point and the advance
 *           calls since, replayed on restore), so a restored CS instance continues bit for bit
 *           as the original did (no solver restart, which would change the step sequence).
 * Everything else in inst_t is scratch (rebuilt on every evaluation) or a setting of the
 * instance (callbacks, name, logging).  A field added to inst_t that carries information from
 * one call to the next must be added to st_body. */

#define ST_VERSION 2u
#define ST_BOM 0x01020304u
#define ST_TAG 0x4c47464d55535431ull

typedef struct {
    char magic[8];
    unsigned int version, bom;
    unsigned long long total, fingerprint;
    int nx, ny, np, nz, nclocks, nvars, fmu_type, solver_n;
    char model[128];
} st_header;

typedef struct {
    unsigned long long tag;
    size_t n;           /* bytes of the image that follows */
} st_box;

static unsigned char *st_image(st_box *b) { return (unsigned char *)(b + 1); }

static unsigned long long st_fnv(unsigned long long h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    if (!p) return h;
    for (i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ull; }
    return h;
}

static unsigned long long st_fingerprint(void)
{
    unsigned long long h = 1469598103934665603ull;
    int sz[13];
    sz[0] = M->nx; sz[1] = M->ny; sz[2] = M->np; sz[3] = M->nz; sz[4] = M->ndisc; sz[5] = M->nact;
    sz[6] = M->nblocks; sz[7] = M->niblocks; sz[8] = M->npre; sz[9] = M->ntimeev; sz[10] = M->ndyntime;
    sz[11] = M->nclocks; sz[12] = M->nvars;
    h = st_fnv(h, M->name, strlen(M->name));
    h = st_fnv(h, sz, sizeof sz);
    if (M->nvars > 0) {
        h = st_fnv(h, M->var_kind, sizeof(int) * (size_t)M->nvars);
        h = st_fnv(h, M->var_index, sizeof(int) * (size_t)M->nvars);
        h = st_fnv(h, M->var_type, sizeof(int) * (size_t)M->nvars);
    }
    if (M->nz > 0) h = st_fnv(h, M->rel_mem, sizeof(int) * (size_t)M->nz);
    if (M->npre > 0) h = st_fnv(h, M->pre_dest, sizeof(int) * (size_t)M->npre);
    return h;
}

/* read (load) or write the body; with b->p == NULL only count the bytes */
typedef struct { unsigned char *p; size_t n; } st_buf;

static void st_io(st_buf *b, void *v, size_t n, int load)
{
    if (n == 0) return;
    if (b->p) {
        if (load) memcpy(v, b->p + b->n, n);
        else memcpy(b->p + b->n, v, n);
    }
    b->n += n;
}

/* write n bytes of v (a read-only vector) */
static void st_out(st_buf *b, const void *v, size_t n)
{
    if (n && b->p) memcpy(b->p + b->n, v, n);
    b->n += n;
}

static void st_body(inst_t *c, st_buf *b, int load)
{
    int fl[10];
    double sc[5];
    size_t nz = (size_t)M->nz;
    fl[0] = c->state; fl[1] = c->dirty; fl[2] = c->terminate; fl[3] = c->error; fl[4] = c->stop_defined;
    fl[5] = c->nclk_active; fl[6] = c->init_mode; fl[7] = c->need_reset; fl[8] = c->refresh_in_rows; fl[9] = c->event_pending;
    sc[0] = c->t; sc[1] = c->next_time; sc[2] = c->rtol; sc[3] = c->tstop; sc[4] = c->t_event;
    st_io(b, fl, sizeof fl, load);
    st_io(b, sc, sizeof sc, load);
    st_io(b, c->clk_last, sizeof c->clk_last, load);
    st_io(b, c->Y, sizeof(double) * (size_t)M->ny, load);
    if (load) st_io(b, lg_p_write(c), sizeof(double) * (size_t)M->np, 1);
    else st_out(b, c->P, sizeof(double) * (size_t)M->np);
    st_io(b, c->z, sizeof(double) * nz, load);
    st_io(b, c->zpre, sizeof(double) * nz, load);
    st_io(b, c->zscale, sizeof(double) * nz, load);
    st_io(b, c->zlast, sizeof(double) * nz, load);
    st_io(b, c->zcross, sizeof(int) * nz, load);
    st_io(b, c->zeno, sizeof(double) * 3 * nz, load);
    st_io(b, c->ysc, sizeof(double) * (size_t)M->ny, load);
    if (load && b->p) {
        c->state = fl[0]; c->dirty = fl[1]; c->terminate = fl[2]; c->error = fl[3]; c->stop_defined = fl[4];
        c->nclk_active = fl[5]; c->init_mode = fl[6]; c->need_reset = fl[7]; c->refresh_in_rows = fl[8]; c->event_pending = fl[9];
        c->t = sc[0]; c->next_time = sc[1]; c->rtol = sc[2]; c->tstop = sc[3]; c->t_event = sc[4];
    }
}

static size_t st_body_size(inst_t *c)
{
    st_buf b = {NULL, 0};
    st_body(c, &b, 0);
    return b.n;
}

static void st_fill_header(inst_t *c, st_header *h, size_t total, int solver_n)
{
    memset(h, 0, sizeof *h);
    memcpy(h->magic, "LGFMI2S", 8);
    h->version = ST_VERSION;
    h->bom = ST_BOM;
    h->total = (unsigned long long)total;
    h->fingerprint = st_fingerprint();
    h->nx = M->nx; h->ny = M->ny; h->np = M->np; h->nz = M->nz; h->nclocks = M->nclocks; h->nvars = M->nvars;
    h->fmu_type = (int)c->type;
    h->solver_n = solver_n;
    strncpy(h->model, M->name, sizeof h->model - 1);
}

/* 0 when image (n bytes) is an FMU state of this model and FMU type, else -1 with the reason logged */
static int st_check(inst_t *c, const char *fn, const unsigned char *img, size_t n, st_header *h)
{
    char name[sizeof h->model + 1];
    if (!img || n < sizeof *h) {
        st_error(c, fn, "%lu bytes are no FMU state of this FMU (too short for the header)", (unsigned long)n);
        return -1;
    }
    memcpy(h, img, sizeof *h);
    if (memcmp(h->magic, "LGFMI2S", 8) != 0) {
        st_error(c, fn, "the data is no FMU state of a LandingGear rumoca-target FMU (bad magic)");
        return -1;
    }
    if (h->bom != ST_BOM) {
        st_error(c, fn, "the FMU state was serialized on a platform of another byte order");
        return -1;
    }
    if (h->version != ST_VERSION) {
        st_error(c, fn, "FMU state format version %u, this FMU reads version %u", h->version, ST_VERSION);
        return -1;
    }
    memcpy(name, h->model, sizeof h->model);
    name[sizeof h->model] = 0;
    if (h->fingerprint != st_fingerprint() || h->nx != M->nx || h->ny != M->ny || h->np != M->np ||
        h->nz != M->nz || h->nclocks != M->nclocks || h->nvars != M->nvars || strcmp(name, M->name) != 0) {
        st_error(c, fn, "the FMU state belongs to another model: '%s' (%d states, %d variables, %d indicators), "
                 "this FMU is '%s' (%d states, %d variables, %d indicators)",
                 name, h->nx, h->nvars, h->nz, M->name, M->nx, M->nvars, M->nz);
        return -1;
    }
    if (h->fmu_type != (int)c->type) {
        st_error(c, fn, "the FMU state was taken of a %s instance, this instance is %s",
                 h->fmu_type == LG_CS ? "Co-Simulation" : "Model Exchange",
                 c->type == LG_CS ? "Co-Simulation" : "Model Exchange");
        return -1;
    }
    if (h->solver_n < 0 || h->total != (unsigned long long)n ||
        n != sizeof *h + st_body_size(c) + sizeof(double) * (size_t)h->solver_n) {
        st_error(c, fn, "FMU state of %lu bytes is truncated or corrupt (header says %llu)", (unsigned long)n, h->total);
        return -1;
    }
    return 0;
}

static st_box *st_alloc(inst_t *c, size_t n)
{
    st_box *b = (st_box *)xcalloc(c, sizeof(st_box) + n, 1);
    if (!b) return NULL;
    b->tag = ST_TAG;
    b->n = n;
    return b;
}

static int st_valid_box(const st_box *b) { return b && b->tag == ST_TAG; }

int lg_get_state(inst_t *c, const char *fn, void **FMUstate)
{
    st_box *box;
    st_header h;
    st_buf b;
    int sn = c && c->solver ? (int)lg_solver_state_size(c->solver) : 0;
    size_t n;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!FMUstate) return st_error(c, fn, "FMUstate pointer is NULL");
    n = sizeof h + st_body_size(c) + sizeof(double) * (size_t)sn;
    box = (st_box *)*FMUstate;
    if (st_valid_box(box) && box->n != n) { box->tag = 0; xfree(c, box); box = NULL; }
    if (!st_valid_box(box)) box = st_alloc(c, n);   /* NULL on entry: a new state */
    if (!box) return st_error(c, fn, "out of memory (%lu bytes)", (unsigned long)n);
    st_fill_header(c, &h, n, sn);
    memcpy(st_image(box), &h, sizeof h);
    b.p = st_image(box) + sizeof h;
    b.n = 0;
    st_body(c, &b, 0);
    if (sn) {
        /* through an aligned buffer: the image offset need not be a multiple of 8 */
        double *snap = (double *)xcalloc(c, (size_t)sn, sizeof(double));
        if (!snap) { box->tag = 0; xfree(c, box); *FMUstate = NULL; return st_error(c, fn, "out of memory"); }
        lg_solver_state_get(c->solver, snap);
        memcpy(b.p + b.n, snap, sizeof(double) * (size_t)sn);
        xfree(c, snap);
    }
    *FMUstate = box;
    return LG_OK;
}

static int st_apply(inst_t *c, const char *fn, const unsigned char *img, size_t n)
{
    st_header h;
    st_buf b;
    double rtol_now = c->rtol, *snap = NULL;
    if (st_check(c, fn, img, n, &h)) return LG_ERROR;
    if (h.solver_n > 0) {
        /* the solver snapshot is copied out first: img may not be aligned for doubles */
        snap = (double *)xcalloc(c, (size_t)h.solver_n, sizeof(double));
        if (!snap) return st_error(c, fn, "out of memory");
        memcpy(snap, img + sizeof h + st_body_size(c), sizeof(double) * (size_t)h.solver_n);
    }
    b.p = (unsigned char *)img + sizeof h;
    b.n = 0;
    st_body(c, &b, 1);
    if (h.solver_n > 0) {
        if (c->solver && (c->rtol != rtol_now || lg_solver_state_size(c->solver) != (size_t)h.solver_n)) {
            lg_solver_free(c->solver);
            c->solver = NULL;
        }
        if (!c->solver) c->solver = new_solver(c);
        if (!c->solver || lg_solver_state_set(c->solver, snap, (size_t)h.solver_n) != 0) {
            xfree(c, snap);
            snprintf(c->msg, sizeof c->msg, "%s: cannot restore the ODE solver of the FMU state", fn);
            return fail(c);
        }
        xfree(c, snap);
    } else if (c->solver) {
        /* a state taken before the end of initialization: the end of initialisation creates the
         * solver again */
        if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
            lg_solver_free(c->solver);
            c->solver = NULL;
        } else {
            lg_solver_reset(c->solver, c->t, c->Y);
        }
    }
    return LG_OK;
}

int lg_set_state(inst_t *c, const char *fn, void *FMUstate)
{
    st_box *box = (st_box *)FMUstate;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!st_valid_box(box)) return st_error(c, fn, "not an FMUstate of this FMU (NULL or freed)");
    return st_apply(c, fn, st_image(box), box->n);
}

int lg_free_state(inst_t *c, const char *fn, void **FMUstate)
{
    st_box *box;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!FMUstate || !*FMUstate) return LG_OK;   /* NULL: ignored */
    box = (st_box *)*FMUstate;
    if (!st_valid_box(box)) return st_error(c, fn, "not an FMUstate of this FMU");
    box->tag = 0;
    xfree(c, box);
    *FMUstate = NULL;
    return LG_OK;
}

int lg_state_size(inst_t *c, const char *fn, void *FMUstate, size_t *size)
{
    st_box *box = (st_box *)FMUstate;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!st_valid_box(box) || !size) return st_error(c, fn, "not an FMUstate of this FMU");
    *size = box->n;
    return LG_OK;
}

int lg_serialize_state(inst_t *c, const char *fn, void *FMUstate, unsigned char *serializedState, size_t size)
{
    st_box *box = (st_box *)FMUstate;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!st_valid_box(box)) return st_error(c, fn, "not an FMUstate of this FMU");
    if (!serializedState || size < box->n)
        return st_error(c, fn, "buffer of %lu bytes, the FMU state needs %lu",
                        (unsigned long)size, (unsigned long)box->n);
    memcpy(serializedState, st_image(box), box->n);
    return LG_OK;
}

int lg_deserialize_state(inst_t *c, const char *fn, const unsigned char *serializedState, size_t size, void **FMUstate)
{
    st_header h;
    st_box *box;
    if (!c) return LG_ERROR;   /* the API layer checks nothing else: allowed in every state */
    if (!FMUstate) return st_error(c, fn, "FMUstate pointer is NULL");
    if (st_check(c, fn, (const unsigned char *)serializedState, size, &h)) return LG_ERROR;
    /* always a new copy (*FMUstate on entry is not read: importers may pass anything) */
    box = st_alloc(c, size);
    if (!box) return st_error(c, fn, "out of memory (%lu bytes)", (unsigned long)size);
    memcpy(st_image(box), serializedState, size);
    *FMUstate = box;
    return LG_OK;
}

