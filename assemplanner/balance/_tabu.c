/* Tabu search for a SALBP plan on m stations with every load <= c: the compiled core of
 * `assemplanner.balance.tabu` (which documents the method and holds the pure-Python
 * fallback: the same moves and ranking, with its own random numbers).
 *
 * A state gives every task a station, always respecting precedence; its cost is the
 * overload, the sum over stations of max(0, load - c).  Each iteration takes the best move
 * of a task on an overloaded station (when none can move: on a station next to one): a
 * shift to another station its neighbours allow, or a swap with a shorter task there.  Moves are ranked by the change in overload, then in the
 * sum of squared loads (evening out makes room), then at random.  A task that left a station
 * may not return there for a random tenure unless that reaches a new best overload.
 *
 * It only finds plans (overload 0); it proves nothing.  It holds no Python objects while it
 * runs, so it releases the GIL.
 */
#include "_core.h"

#define MAX_TASKS_TIMES_STATIONS 1e7  /* tabu.MAX_TASKS_TIMES_STATIONS */

typedef struct {
    int n, m, c;
    const int *t;
    int *pred_start, *pred;  /* CSR lists of direct predecessors */
    int *succ_start, *succ;  /* and direct successors */
    int *st;                 /* station of each task */
    long long *load;
    int *mem, *cnt, *pos;    /* mem[k * n + p]: the tasks of station k; pos: a task's place there */
    long long *tabu;         /* tabu[i * m + k]: iteration until which i may not enter k */
    uint64_t rng;
} Tabu;

static long long over(long long load, int c) { return load > c ? load - c : 0; }

static void window(const Tabu *s, int i, int *lo, int *hi) {
    int a = 0, b = s->m - 1;
    for (int q = s->pred_start[i]; q < s->pred_start[i + 1]; q++)
        if (s->st[s->pred[q]] > a) a = s->st[s->pred[q]];
    for (int q = s->succ_start[i]; q < s->succ_start[i + 1]; q++)
        if (s->st[s->succ[q]] < b) b = s->st[s->succ[q]];
    *lo = a;
    *hi = b;
}

static int related(const Tabu *s, int i, int j) {
    for (int q = s->pred_start[i]; q < s->pred_start[i + 1]; q++)
        if (s->pred[q] == j) return 1;
    for (int q = s->succ_start[i]; q < s->succ_start[i + 1]; q++)
        if (s->succ[q] == j) return 1;
    return 0;
}

static void move_task(Tabu *s, int i, int k) {
    int old = s->st[i];
    int p = s->pos[i], last = s->mem[(size_t)old * s->n + s->cnt[old] - 1];
    s->mem[(size_t)old * s->n + p] = last;
    s->pos[last] = p;
    s->cnt[old]--;
    s->load[old] -= s->t[i];
    s->pos[i] = s->cnt[k];
    s->mem[(size_t)k * s->n + s->cnt[k]++] = i;
    s->load[k] += s->t[i];
    s->st[i] = k;
}

typedef struct {
    long long d, dq;
    uint64_t r;
    int i, k2, j;  /* j < 0: a shift */
} Move;

static int better(const Move *a, const Move *b) {
    if (a->d != b->d) return a->d < b->d;
    if (a->dq != b->dq) return a->dq < b->dq;
    return a->r < b->r;
}

/* Returns the best overload reached; best_st holds its assignment. */
static long long run(Tabu *s, int *best_st, double deadline, long long iter_limit, volatile const char *stop,
                     long long *iters) {
    const int n = s->n, m = s->m, c = s->c;
    long long f = 0;
    for (int k = 0; k < m; k++) f += over(s->load[k], c);
    long long best = f;
    memcpy(best_st, s->st, n * sizeof(int));
    long long it = 0;
    while (f > 0) {
        if ((it & 63) == 0 && (now() > deadline || (stop && stop[0]))) break;
        if (iter_limit && it >= iter_limit) break;
        it++;
        Move bestm = {0, 0, 0, -1, -1, -1};
        int have = 0;
        for (int wide = 0; wide < 2 && !have; wide++)
        for (int k = 0; k < m; k++) {
            /* The tasks of overloaded stations; when none of them can move, also those of
             * their neighbours (moving one may free a window). */
            if (s->load[k] <= c && !(wide && ((k > 0 && s->load[k - 1] > c) || (k + 1 < m && s->load[k + 1] > c))))
                continue;
            for (int p = 0; p < s->cnt[k]; p++) {
                int i = s->mem[(size_t)k * n + p], lo, hi;
                const long long ti = s->t[i];
                window(s, i, &lo, &hi);
                for (int k2 = lo; k2 <= hi; k2++) {
                    if (k2 == k) continue;
                    const long long L = s->load[k], L2 = s->load[k2];
                    const int tabu_in = s->tabu[(size_t)i * m + k2] > it;
                    Move mv;
                    mv.d = over(L - ti, c) - over(L, c) + over(L2 + ti, c) - over(L2, c);
                    mv.dq = 2 * ti * (L2 - L + ti);
                    mv.i = i; mv.k2 = k2; mv.j = -1;
                    if (!tabu_in || f + mv.d < best) {
                        mv.r = splitmix(&s->rng);
                        if (!have || better(&mv, &bestm)) { bestm = mv; have = 1; }
                    }
                    for (int q = 0; q < s->cnt[k2]; q++) {
                        int j = s->mem[(size_t)k2 * n + q], lo2, hi2;
                        const long long delta = ti - s->t[j];
                        if (delta <= 0) continue;
                        window(s, j, &lo2, &hi2);
                        if (k < lo2 || k > hi2 || related(s, i, j)) continue;
                        mv.d = over(L - delta, c) - over(L, c) + over(L2 + delta, c) - over(L2, c);
                        mv.dq = 2 * delta * (L2 - L + delta);
                        mv.j = j;
                        if ((tabu_in || s->tabu[(size_t)j * m + k] > it) && f + mv.d >= best) continue;
                        mv.r = splitmix(&s->rng);
                        if (!have || better(&mv, &bestm)) { bestm = mv; have = 1; }
                    }
                }
            }
        }
        if (!have) {  /* every move is tabu: forget them all */
            memset(s->tabu, 0, (size_t)n * m * sizeof(long long));
            continue;
        }
        const int k = s->st[bestm.i];
        move_task(s, bestm.i, bestm.k2);
        s->tabu[(size_t)bestm.i * m + k] = it + 5 + (long long)(splitmix(&s->rng) % 11);
        if (bestm.j >= 0) {
            move_task(s, bestm.j, k);
            s->tabu[(size_t)bestm.j * m + bestm.k2] = it + 5 + (long long)(splitmix(&s->rng) % 11);
        }
        f += bestm.d;
        if (f < best) {
            best = f;
            memcpy(best_st, s->st, n * sizeof(int));
        }
    }
    *iters = it;
    return best;
}

/* ---- Python binding ---- */

PyDoc_STRVAR(search_doc,
"search(times, preds, m, c, stations, time_limit, seed=0, stop=None, iter_limit=0)\n"
"-> (overload, stations, iterations)\n\n"
"times[i], preds[i] (direct predecessors); stations[i]: the start station (0..m-1) of task i,\n"
"respecting precedence. Returns the smallest overload reached (0: every load <= c) and the\n"
"station of each task in that state. Stops at overload 0, the time or iteration limit, or\n"
"when stop[0] is set.");

static PyObject *py_search(PyObject *self, PyObject *args, PyObject *kw) {
    static char *names[] = {"times", "preds", "m", "c", "stations", "time_limit", "seed", "stop", "iter_limit", NULL};
    PyObject *times_o, *preds_o, *st_o, *stop_o = Py_None;
    int m, c;
    double time_limit;
    unsigned long long seed = 0;
    long long iter_limit = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OOiiOd|KOL", names, &times_o, &preds_o, &m, &c, &st_o,
                                     &time_limit, &seed, &stop_o, &iter_limit))
        return NULL;
    Tabu s;
    memset(&s, 0, sizeof s);
    int *times = NULL, *st = NULL, *best_st = NULL, *npred = NULL;
    int **plists = NULL;
    Py_ssize_t n = 0, n2, *plen = NULL;
    Py_buffer stopbuf = {0};
    int have_stop = 0;
    PyObject *result = NULL;
    if (!int_list(times_o, &times, &n)) return NULL;
    if (!int_list(st_o, &st, &n2)) { free(times); return NULL; }
    if (n2 != n || PySequence_Size(preds_o) != n) {
        PyErr_SetString(PyExc_ValueError, "times, preds and stations must have the same length");
        goto fail;
    }
    if (m <= 0 || c <= 0) { PyErr_SetString(PyExc_ValueError, "m and c must be positive"); goto fail; }
    if ((double)n * m > MAX_TASKS_TIMES_STATIONS) {  /* 12 bytes each: 120 MB */
        PyErr_SetString(PyExc_MemoryError, "too many tasks times stations");
        goto fail;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        if (times[i] < 0) { PyErr_SetString(PyExc_ValueError, "task times must be non-negative"); goto fail; }
        if (st[i] < 0 || st[i] >= m) { PyErr_SetString(PyExc_ValueError, "a start station is out of range"); goto fail; }
    }
    s.n = (int)n; s.m = m; s.c = c; s.t = times; s.st = st;
    s.rng = seed;
    plists = calloc(n ? n : 1, sizeof(int *));
    plen = calloc(n ? n : 1, sizeof(Py_ssize_t));
    npred = calloc(n + 1, sizeof(int));
    if (!plists || !plen || !npred) { PyErr_NoMemory(); goto fail; }
    Py_ssize_t edges = 0;
    for (Py_ssize_t j = 0; j < n; j++) {
        PyObject *pj = PySequence_GetItem(preds_o, j);
        if (!pj) goto fail;
        int ok = int_list(pj, &plists[j], &plen[j]);
        Py_DECREF(pj);
        if (!ok) goto fail;
        for (Py_ssize_t q = 0; q < plen[j]; q++) {
            int i = plists[j][q];
            if (i < 0 || i >= n || i == j) { PyErr_SetString(PyExc_ValueError, "a predecessor is out of range"); goto fail; }
            if (st[i] > st[j]) { PyErr_SetString(PyExc_ValueError, "the start stations break precedence"); goto fail; }
            npred[i]++;  /* successor counts, for the CSR below */
        }
        edges += plen[j];
    }
    s.pred_start = malloc((n + 1) * sizeof(int));
    s.succ_start = malloc((n + 1) * sizeof(int));
    s.pred = malloc((edges ? edges : 1) * sizeof(int));
    s.succ = malloc((edges ? edges : 1) * sizeof(int));
    s.load = calloc(m, sizeof(long long));
    s.mem = malloc((size_t)n * m * sizeof(int) + 1);
    s.cnt = calloc(m, sizeof(int));
    s.pos = malloc((n ? n : 1) * sizeof(int));
    s.tabu = calloc((size_t)n * m + 1, sizeof(long long));
    best_st = malloc((n ? n : 1) * sizeof(int));
    if (!s.pred_start || !s.succ_start || !s.pred || !s.succ || !s.load || !s.mem || !s.cnt || !s.pos || !s.tabu
        || !best_st) { PyErr_NoMemory(); goto fail; }
    s.pred_start[0] = s.succ_start[0] = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        s.pred_start[i + 1] = s.pred_start[i] + (int)plen[i];
        s.succ_start[i + 1] = s.succ_start[i] + npred[i];
        npred[i] = s.succ_start[i];  /* now the next free successor slot of i */
    }
    for (Py_ssize_t j = 0; j < n; j++)
        for (Py_ssize_t q = 0; q < plen[j]; q++) {
            int i = plists[j][q];
            s.pred[s.pred_start[j] + q] = i;
            s.succ[npred[i]++] = (int)j;
        }
    for (Py_ssize_t i = 0; i < n; i++) {
        int k = st[i];
        s.pos[i] = s.cnt[k];
        s.mem[(size_t)k * n + s.cnt[k]++] = (int)i;
        s.load[k] += times[i];
    }
    if (stop_o != Py_None) {
        if (PyObject_GetBuffer(stop_o, &stopbuf, PyBUF_SIMPLE) < 0) goto fail;
        have_stop = 1;
        if (stopbuf.len < 1) { PyErr_SetString(PyExc_ValueError, "stop must hold at least one byte"); goto fail; }
    }
    long long best, iters = 0;
    Py_BEGIN_ALLOW_THREADS
    best = run(&s, best_st, now() + time_limit, iter_limit, have_stop ? (volatile const char *)stopbuf.buf : NULL,
               &iters);
    Py_END_ALLOW_THREADS
    PyObject *out = PyList_New(n);
    if (!out) goto fail;
    for (Py_ssize_t i = 0; i < n; i++) PyList_SET_ITEM(out, i, PyLong_FromLong(best_st[i]));
    result = Py_BuildValue("(LNL)", best, out, iters);
fail:
    if (have_stop) PyBuffer_Release(&stopbuf);
    if (plists)
        for (Py_ssize_t j = 0; j < n; j++) free(plists[j]);
    free(plists); free(plen); free(npred);
    free(s.pred_start); free(s.succ_start); free(s.pred); free(s.succ);
    free(s.load); free(s.mem); free(s.cnt); free(s.pos); free(s.tabu);
    free(times); free(st); free(best_st);
    return result;
}

static PyMethodDef methods[] = {
    {"search", (PyCFunction)(void (*)(void))py_search, METH_VARARGS | METH_KEYWORDS, search_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_tabu", "Compiled tabu search for SALBP plans.", -1, methods};

PyMODINIT_FUNC PyInit__tabu(void) { return PyModule_Create(&module); }
