/* Station-oriented branch, bound and remember for SALBP feasibility: can the tasks be
 * placed on at most m stations with cycle time c?  The compiled core of
 * `assemplanner.balance.search` (which documents the method and holds the pure-Python
 * fallback); written after Scholl & Klein's SALOME (1997) and Sewell & Jacobson's BB&R (2012).
 *
 * Tasks are renumbered internally in a topological order that puts long positional
 * weights first, so a bitset iterated from low to high bits is that priority order and every
 * successor of a task has a higher index.  Stations are filled one after another.  Each
 * station gets a maximal load (no further available task fits), at least as large as the
 * idle time left allows, with every task whose latest station has come placed, and not
 * dominated in Jackson's sense (a load holding j is dropped when an available task i with
 * t_i >= t_j and succ*(i) >= succ*(j) could replace j).  The remaining tasks must fit the
 * remaining stations by the bin-packing bounds LB1-LB3, and every set of assigned tasks
 * that was searched is remembered with its station number, so it is never searched again.
 * The loads of a station are all generated first and tried fullest first (then those with
 * the fewest tasks, which keeps small tasks for filling later stations).
 *
 * The search is complete: "infeasible" is a proof.  It holds no Python objects while it
 * runs, so it releases the GIL (the exact solver races CP-SAT in another thread).
 */
#include "_core.h"

typedef uint64_t word;

enum { FOUND = 1, FAIL = 0, ABORT = -1 };

typedef struct {
    int n, W, c, m;
    long long total, idle_budget;
    int *t;            /* times, internal order */
    int *earliest;     /* E_i, 1-based */
    word *pred;        /* n*W direct predecessors */
    int **succ;        /* direct successors */
    int *nsucc;
    word *dom;         /* n*W: tasks that dominate task j */
    word *deadline;    /* (m+2)*W: tasks whose latest station is <= k */
    word *full;
    word *big, *half, *w6[4];
    uint64_t *zob;
    int *by_time;      /* tasks by time, descending (for L2) */
    int *sizes;        /* scratch: remaining sizes, descending */
    long long *ps;     /* scratch: prefix sums */
    word *sinks;       /* tasks without successors */
    /* scratch for generating the loads of one station */
    word *avail;       /* (n+2)*W, one bitset per extension depth */
    word *S;           /* current load */
    long long *reach;  /* reach[i]: time of the tasks >= i that could still join this station */
    /* children pool: each child is [idle, size and sequence, hash, S...] */
    word *pool;
    size_t pool_len, pool_cap, pool_max;
    /* memory of searched states */
    uint64_t *mh;      /* hash, 0 = empty */
    word *mset;        /* W per slot */
    int *mk;           /* station number it was searched at */
    size_t mcap, mcount, mmax;
    /* assigned sets along the path and the plan */
    word *path;        /* (m+2)*W */
    word *plan;        /* m*W */
    long long nodes, node_limit;
    double deadline_time;
    volatile const char *stop;
    int aborted;
    int strategy;      /* 0: depth-first, 1: cyclic best-first, 2: lazy depth-first */
    int found;         /* lazy depth-first: a plan is complete, unwind */
    word *lazy_avail, *lazy_S;   /* lazy depth-first: scratch per station */
    long long *lazy_reach, *used_at;
    uint64_t *hash_at;
} Ctx;

#define BIT(s, i) (((s)[(i) >> 6] >> ((i) & 63)) & 1ULL)
#define SET(s, i) ((s)[(i) >> 6] |= 1ULL << ((i) & 63))
#define CLR(s, i) ((s)[(i) >> 6] &= ~(1ULL << ((i) & 63)))

/* Martello & Toth's bin-packing bound L2 for sizes a[0..r-1] sorted descending (all <= c):
 * for a threshold k <= c/2, items above c - k and those in (c/2, c - k] each need a bin
 * (J1, J2), and the items in [k, c/2] (J3) that do not fit J2's free space need more bins.
 * ps: r + 1 prefix-sum slots of scratch. */
static int l2_bound(const int *a, int r, int c, long long *ps) {
    ps[0] = 0;
    for (int j = 0; j < r; j++) ps[j + 1] = ps[j] + a[j];
    int ph = 0;
    while (ph < r && 2LL * a[ph] > c) ph++;
    int best = 0, p1 = 0, p3 = r, prev = -1;
    for (int j = r; j >= ph; j--) {  /* k = 0, then every distinct size <= c/2, ascending */
        int k = j == r ? 0 : a[j];
        if (k == prev) continue;
        prev = k;
        while (p1 < ph && a[p1] > c - k) p1++;
        while (p3 > ph && a[p3 - 1] < k) p3--;
        long long free2 = (long long)(ph - p1) * c - (ps[ph] - ps[p1]);
        long long extra = (ps[p3] - ps[ph]) - free2;
        int v = ph + (extra > 0 ? (int)((extra + c - 1) / c) : 0);
        if (v > best) best = v;
    }
    return best;
}

/* max(LB1, LB2, LB3, L2): the stations the tasks of s need or, with `outside`, the tasks not
 * in s (at every node: the tasks left to place). */
static int bin_lb(const Ctx *x, const word *s, int outside) {
    int W = x->W, c = x->c, r = 0;
    long long sum = 0;
    for (int q = 0; q < x->n; q++) {
        int i = x->by_time[q];
        if ((int)BIT(s, i) != outside) {
            x->sizes[r++] = x->t[i];
            sum += x->t[i];
        }
    }
    if (sum <= 0) return 0;
    word flip = outside ? ~0ULL : 0;
    int big = 0, half = 0;
    long long w6 = 0;
    for (int w = 0; w < W; w++) {
        word in = (s[w] ^ flip) & x->full[w];
        big += __builtin_popcountll(x->big[w] & in);
        half += __builtin_popcountll(x->half[w] & in);
        w6 += 6LL * __builtin_popcountll(x->w6[0][w] & in) + 4LL * __builtin_popcountll(x->w6[1][w] & in)
            + 3LL * __builtin_popcountll(x->w6[2][w] & in) + 2LL * __builtin_popcountll(x->w6[3][w] & in);
    }
    int lb = (int)((sum + c - 1) / c);
    int lb2 = big + (half + 1) / 2;
    int lb3 = (int)((w6 + 5) / 6);
    int l2 = l2_bound(x->sizes, r, c, x->ps);
    if (lb2 > lb) lb = lb2;
    if (lb3 > lb) lb = lb3;
    return l2 > lb ? l2 : lb;
}

/* ---- memory ---- */

static int mem_find(const Ctx *x, const word *s, uint64_t h, size_t *slot) {
    h |= 1; /* 0 marks an empty slot */
    size_t mask = x->mcap - 1, p = h & mask;
    while (x->mh[p]) {
        if (x->mh[p] == h && memcmp(x->mset + p * x->W, s, x->W * sizeof(word)) == 0) {
            *slot = p;
            return 1;
        }
        p = (p + 1) & mask;
    }
    *slot = p;
    return 0;
}

static int mem_grow(Ctx *x) {
    size_t ncap = x->mcap * 2, mask = ncap - 1;
    uint64_t *nh = calloc(ncap, sizeof(uint64_t));
    word *ns = malloc(ncap * x->W * sizeof(word));
    int *nk = malloc(ncap * sizeof(int));
    if (!nh || !ns || !nk) { free(nh); free(ns); free(nk); return 0; }
    for (size_t p = 0; p < x->mcap; p++) {
        if (!x->mh[p]) continue;
        size_t q = x->mh[p] & mask;
        while (nh[q]) q = (q + 1) & mask;
        nh[q] = x->mh[p];
        memcpy(ns + q * x->W, x->mset + p * x->W, x->W * sizeof(word));
        nk[q] = x->mk[p];
    }
    free(x->mh); free(x->mset); free(x->mk);
    x->mh = nh; x->mset = ns; x->mk = nk; x->mcap = ncap;
    return 1;
}

/* Record that set s was reached at station k. Returns 0 when it had already been reached
 * with k or fewer stations (nothing to search), else 1. */
static int mem_put(Ctx *x, const word *s, uint64_t h, int k) {
    size_t slot;
    h |= 1;
    if (mem_find(x, s, h, &slot)) {
        if (x->mk[slot] <= k) return 0;
        x->mk[slot] = k;
        return 1;
    }
    if (2 * (x->mcount + 1) > x->mcap) {
        if (2 * x->mcap > x->mmax || !mem_grow(x)) return 1; /* full: forget, stay correct */
        mem_find(x, s, h, &slot);
    }
    x->mh[slot] = h;
    memcpy(x->mset + slot * x->W, s, x->W * sizeof(word));
    x->mk[slot] = k;
    x->mcount++;
    return 1;
}

/* ---- loads of one station ---- */

static int tick(Ctx *x) {
    x->nodes++;
    if ((x->nodes & 1023) == 0) {
        if ((x->stop && *x->stop) || now() > x->deadline_time) x->aborted = 1;
    }
    if (x->node_limit && x->nodes > x->node_limit) x->aborted = 1;
    return x->aborted;
}

static int push_child(Ctx *x, int load, uint64_t hS, uint64_t seq) {
    size_t need = x->pool_len + x->W + 3;
    if (need > x->pool_cap) {
        size_t ncap = x->pool_cap ? x->pool_cap * 2 : 4096;
        while (ncap < need) ncap *= 2;
        if (ncap > x->pool_max) { x->aborted = 1; return 0; }
        word *np = realloc(x->pool, ncap * sizeof(word));
        if (!np) { x->aborted = 1; return 0; }
        x->pool = np;
        x->pool_cap = ncap;
    }
    word *e = x->pool + x->pool_len;
    int size = 0;
    for (int w = 0; w < x->W; w++) size += __builtin_popcountll(x->S[w]);
    e[0] = (uint64_t)(x->c - load);            /* fullest first, */
    e[1] = ((uint64_t)size << 40) | (seq & 0xffffffffffULL);  /* then fewest tasks, then generation order */
    e[2] = hS;
    memcpy(e + 3, x->S, x->W * sizeof(word));
    x->pool_len = need;
    return 1;
}

static void lazy_descend(Ctx *x, int k, const word *A, int load, uint64_t hS);

/* Extend the load S (time `load`, highest task `last`) of station k from the available
 * tasks avail[d]; push every maximal, admissible, undominated load. */
static void extend(Ctx *x, int k, const word *A, int load, int last, int d, int min_load, uint64_t hS, uint64_t *seq) {
    if (tick(x)) return;
    /* Tasks join in increasing index, so the load can grow at most by reach[last + 1]. */
    if (load + x->reach[last + 1] < min_load) return;
    int W = x->W, c = x->c;
    const word *av = x->avail + (size_t)d * W;
    word *nav = x->avail + (size_t)(d + 1) * W;
    int fits_any = 0;
    for (int w = 0; w < W; w++) {
        word b = av[w];
        while (b) {
            int i = (w << 6) + __builtin_ctzll(b);
            b &= b - 1;
            if (load + x->t[i] > c || x->earliest[i] > k) continue;
            fits_any = 1;
            if (i <= last) continue;
            SET(x->S, i);
            memcpy(nav, av, W * sizeof(word));
            CLR(nav, i);
            for (int q = 0; q < x->nsucc[i]; q++) {
                int s = x->succ[i][q];
                const word *ps = x->pred + (size_t)s * W;
                int ok = 1;
                for (int v = 0; v < W; v++)
                    if (ps[v] & ~(A[v] | x->S[v])) { ok = 0; break; }
                if (ok) SET(nav, s);
            }
            extend(x, k, A, load + x->t[i], i, d + 1, min_load, hS ^ x->zob[i], seq);
            if (x->found) return;  /* S holds this station's load of the plan */
            CLR(x->S, i);
            if (x->aborted) return;
        }
    }
    if (fits_any || load == 0 || load < min_load) return;
    const word *dl = x->deadline + (size_t)k * W;
    for (int w = 0; w < W; w++)
        if (dl[w] & ~(A[w] | x->S[w])) return;
    /* A load of tasks without successors can move to the end of the line, so it is only
     * tried when every task left has no successors either. */
    int sink_load = 1, others = 0;
    for (int w = 0; w < W; w++) {
        if (x->S[w] & ~x->sinks[w]) { sink_load = 0; break; }
        if (x->full[w] & ~(A[w] | x->S[w]) & ~x->sinks[w]) others = 1;
    }
    if (sink_load && others) return;
    /* Jackson dominance: j in S replaceable by an available dominating task i. */
    for (int w = 0; w < W; w++) {
        word b = x->S[w];
        while (b) {
            int j = (w << 6) + __builtin_ctzll(b);
            b &= b - 1;
            const word *dj = x->dom + (size_t)j * W;
            for (int v = 0; v < W; v++) {
                word cand = dj[v] & av[v];
                while (cand) {
                    int i = (v << 6) + __builtin_ctzll(cand);
                    cand &= cand - 1;
                    if (load - x->t[j] + x->t[i] <= c && x->earliest[i] <= k) return;
                }
            }
        }
    }
    if (x->strategy == 2) {
        lazy_descend(x, k, A, load, hS);
        return;
    }
    push_child(x, load, hS, (*seq)++);
}

static int cmp_child(const void *a, const void *b) {
    const word *ea = a, *eb = b;
    if (ea[0] != eb[0]) return ea[0] < eb[0] ? -1 : 1;
    return ea[1] < eb[1] ? -1 : ea[1] > eb[1];
}

/* Available tasks (unassigned, predecessors assigned) and reach sums for station k after
 * the assigned set A, into the current scratch; returns the minimum load of station k. */
static int prepare_station(Ctx *x, int k, const word *A, long long used) {
    int W = x->W;
    long long idle_used = (long long)(k - 1) * x->c - used;
    long long min_load = x->c - (x->idle_budget - idle_used);
    word *av = x->avail;
    memset(av, 0, W * sizeof(word));
    for (int i = 0; i < x->n; i++) {
        if (BIT(A, i)) continue;
        const word *pi = x->pred + (size_t)i * W;
        int ok = 1;
        for (int v = 0; v < W; v++)
            if (pi[v] & ~A[v]) { ok = 0; break; }
        if (ok) SET(av, i);
    }
    memset(x->S, 0, W * sizeof(word));
    x->reach[x->n] = 0;
    for (int i = x->n - 1; i >= 0; i--)
        x->reach[i] = x->reach[i + 1] + (!BIT(A, i) && x->earliest[i] <= k ? x->t[i] : 0);
    return (int)(min_load > 0 ? min_load : 0);
}

/* Generate the loads of station k after the assigned set A (time `used`) into the pool
 * (from its current end); -1 when the search must stop, else the number of loads. */
static long long gen_loads(Ctx *x, int k, const word *A, long long used) {
    int min_load = prepare_station(x, k, A, used);
    size_t start = x->pool_len;
    uint64_t seq = 0;
    extend(x, k, A, 0, -1, 0, min_load, 0, &seq);
    if (x->aborted) { x->pool_len = start; return -1; }
    return (long long)((x->pool_len - start) / (x->W + 3));
}

/* ---- depth-first ---- */

/* The tests a depth-first node opens with: all placed, out of stations, searched before
 * with as few stations, out of time, or bounded out. GO_ON when the node must be searched. */
enum { GO_ON = 2 };
static int enter(Ctx *x, int k, const word *A, long long used, uint64_t hA) {
    int done = 1;
    for (int w = 0; w < x->W; w++)
        if (A[w] != x->full[w]) { done = 0; break; }
    if (done) return FOUND;
    if (k > x->m) return FAIL;
    size_t slot;
    if (mem_find(x, A, hA, &slot) && x->mk[slot] <= k) return FAIL;
    if (tick(x)) return ABORT;
    if (k - 1 + bin_lb(x, A, 1) > x->m) {
        mem_put(x, A, hA, k);
        return FAIL;
    }
    return GO_ON;
}

static int station(Ctx *x, int k, long long used, uint64_t hA) {
    int W = x->W;
    word *A = x->path + (size_t)(k - 1) * W;
    int entry = enter(x, k, A, used, hA);
    if (entry != GO_ON) return entry;
    size_t start = x->pool_len;
    if (gen_loads(x, k, A, used) < 0) return ABORT;
    size_t esz = W + 3, count = (x->pool_len - start) / esz;
    qsort(x->pool + start, count, esz * sizeof(word), cmp_child);
    word *B = x->path + (size_t)k * W;
    int result = FAIL;
    for (size_t ci = 0; ci < count; ci++) {
        const word *e = x->pool + start + ci * esz; /* pool may move: re-read each time */
        int load = x->c - (int)e[0];
        for (int w = 0; w < W; w++) B[w] = A[w] | e[3 + w];
        int r = station(x, k + 1, used + load, hA ^ e[2]);
        if (r == FOUND) {
            e = x->pool + start + ci * esz;
            memcpy(x->plan + (size_t)(k - 1) * W, e + 3, W * sizeof(word));
            result = FOUND;
            break;
        }
        if (r == ABORT) { result = ABORT; break; }
    }
    x->pool_len = start;
    if (result == FAIL) mem_put(x, A, hA, k);
    return result;
}

/* ---- lazy depth-first ---- */
/* Depth-first again, but each maximal load is followed the moment it is found, in the
 * positional-weight order of the enumeration (the pure-Python search's order): no station's
 * loads are all generated first, which matters when a station can take a dozen tasks and
 * has millions of loads. Each station keeps its own scratch. */

static int station_lazy(Ctx *x, int k, long long used, uint64_t hA) {
    int W = x->W;
    const word *A = x->path + (size_t)(k - 1) * W;
    int entry = enter(x, k, A, used, hA);
    if (entry != GO_ON) return entry;
    x->avail = x->lazy_avail + (size_t)k * (x->n + 2) * W;
    x->S = x->lazy_S + (size_t)k * W;
    x->reach = x->lazy_reach + (size_t)k * (x->n + 2);
    x->used_at[k] = used;
    x->hash_at[k] = hA;
    int min_load = prepare_station(x, k, A, used);
    uint64_t seq = 0;
    extend(x, k, A, 0, -1, 0, min_load, 0, &seq);
    if (x->found) return FOUND;
    if (x->aborted) return ABORT;
    mem_put(x, A, hA, k);
    return FAIL;
}

static void lazy_descend(Ctx *x, int k, const word *A, int load, uint64_t hS) {
    int W = x->W;
    word *S = x->S, *av = x->avail;
    long long *reach = x->reach;
    word *B = x->path + (size_t)k * W;
    for (int w = 0; w < W; w++) B[w] = A[w] | S[w];
    int r = station_lazy(x, k + 1, x->used_at[k] + load, x->hash_at[k] ^ hS);
    x->S = S; x->avail = av; x->reach = reach;  /* this station's scratch again */
    if (r == FOUND) {
        memcpy(x->plan + (size_t)(k - 1) * W, S, W * sizeof(word));
        x->found = 1;
    } else if (r == ABORT) {
        x->aborted = 1;
    }
}

/* ---- cyclic best-first ---- */
/* States (assigned set, next station k) wait in one heap per station, best (least idle so
 * far, then fewest tasks) first; the search takes the best state of each station in turn,
 * so it neither dives into one corner (depth-first) nor floods one level (breadth-first).
 * Every state is generated at most once per station number thanks to the memory. */

typedef struct { word idle, tie; size_t idx; } Item;
typedef struct { Item *a; size_t len, cap; } Heap;

static int item_less(const Item *p, const Item *q) {
    return p->idle != q->idle ? p->idle < q->idle : p->tie < q->tie;
}

static int heap_push(Heap *h, Item it) {
    if (h->len == h->cap) {
        size_t ncap = h->cap ? h->cap * 2 : 1024;
        Item *na = realloc(h->a, ncap * sizeof(Item));
        if (!na) return 0;
        h->a = na;
        h->cap = ncap;
    }
    size_t i = h->len++;
    while (i > 0) {
        size_t p = (i - 1) / 2;
        if (!item_less(&it, &h->a[p])) break;
        h->a[i] = h->a[p];
        i = p;
    }
    h->a[i] = it;
    return 1;
}

static Item heap_pop(Heap *h) {
    Item top = h->a[0], last = h->a[--h->len];
    size_t i = 0;
    for (;;) {
        size_t l = 2 * i + 1, r = l + 1, b = i;
        const Item *bv = &last;
        if (l < h->len && item_less(&h->a[l], bv)) { b = l; bv = &h->a[l]; }
        if (r < h->len && item_less(&h->a[r], bv)) b = r;
        if (b == i) break;
        h->a[i] = h->a[b];
        i = b;
    }
    if (h->len) h->a[i] = last;
    return top;
}

typedef struct {
    word *set;         /* W per state */
    long long *used;
    uint64_t *hash;
    size_t *parent;
    int *k;
    size_t len, cap, max;
} States;

static size_t state_add(States *st, int W, const word *set, long long used, uint64_t h, size_t parent, int k) {
    if (st->len == st->cap) {
        size_t ncap = st->cap ? st->cap * 2 : 4096;
        if (ncap > st->max) return (size_t)-1;
        word *ns = realloc(st->set, ncap * W * sizeof(word));
        if (ns) st->set = ns;
        long long *nu = realloc(st->used, ncap * sizeof(long long));
        if (nu) st->used = nu;
        uint64_t *nh = realloc(st->hash, ncap * sizeof(uint64_t));
        if (nh) st->hash = nh;
        size_t *np = realloc(st->parent, ncap * sizeof(size_t));
        if (np) st->parent = np;
        int *nk = realloc(st->k, ncap * sizeof(int));
        if (nk) st->k = nk;
        if (!ns || !nu || !nh || !np || !nk) return (size_t)-1;
        st->cap = ncap;
    }
    size_t i = st->len++;
    memcpy(st->set + i * W, set, W * sizeof(word));
    st->used[i] = used;
    st->hash[i] = h;
    st->parent[i] = parent;
    st->k[i] = k;
    return i;
}

static int best_first(Ctx *x) {
    int W = x->W, m = x->m, result = FAIL;
    States st = {0};
    st.max = x->mmax;
    Heap *heaps = calloc(m + 2, sizeof(Heap));
    word *B = malloc(W * sizeof(word));
    if (!heaps || !B) { free(heaps); free(B); return ABORT; }
    memset(B, 0, W * sizeof(word));
    uint64_t h0 = 0x9E3779B97F4A7C15ULL, seq = 0;
    size_t root = state_add(&st, W, B, 0, h0, (size_t)-1, 1);
    if (root == (size_t)-1 || !heap_push(&heaps[1], (Item){0, 0, root})) { result = ABORT; goto done; }
    mem_put(x, B, h0, 1);
    int level = 1;
    for (;;) {
        int l = 0;
        for (int q = 0; q < m; q++) {
            int cand = (level - 1 + q) % m + 1;
            if (heaps[cand].len) { l = cand; break; }
        }
        if (!l) break;  /* every state searched: infeasible */
        level = l % m + 1;
        size_t s = heap_pop(&heaps[l]).idx;
        const word *A = st.set + s * W;
        int k = st.k[s];
        size_t slot;
        if (mem_find(x, A, st.hash[s], &slot) && x->mk[slot] < k) continue;  /* reached with fewer stations */
        if (tick(x)) { result = ABORT; break; }
        long long used = st.used[s];
        uint64_t hA = st.hash[s];
        if (k - 1 + bin_lb(x, A, 1) > m) continue;
        size_t start = x->pool_len;
        long long count = gen_loads(x, k, st.set + s * W, used);
        if (count < 0) { result = ABORT; break; }
        for (long long ci = 0; ci < count && result == FAIL; ci++) {
            if (tick(x)) { result = ABORT; break; }  /* a state can have millions of loads */
            const word *e = x->pool + start + ci * (W + 3);
            A = st.set + s * W;  /* the state store may have moved */
            int done = 1;
            for (int w = 0; w < W; w++) {
                B[w] = A[w] | e[3 + w];
                if (B[w] != x->full[w]) done = 0;
            }
            long long used2 = used + (x->c - (long long)e[0]);
            if (done) {
                memcpy(x->plan + (size_t)(k - 1) * W, e + 3, W * sizeof(word));
                for (size_t q = s; st.parent[q] != (size_t)-1; q = st.parent[q]) {
                    const word *cur = st.set + q * W, *par = st.set + st.parent[q] * W;
                    for (int w = 0; w < W; w++) x->plan[(size_t)(st.k[q] - 2) * W + w] = cur[w] & ~par[w];
                }
                result = FOUND;
                break;
            }
            if (k + 1 > m) continue;
            uint64_t hB = hA ^ e[2];
            if (!mem_put(x, B, hB, k + 1)) continue;
            if (k + bin_lb(x, B, 1) > m) continue;
            size_t ns = state_add(&st, W, B, used2, hB, s, k + 1);
            int size = 0;
            for (int w = 0; w < W; w++) size += __builtin_popcountll(B[w]);
            Item it = {(word)((long long)k * x->c - used2), ((word)size << 40) | (seq++ & 0xffffffffffULL), ns};
            if (ns == (size_t)-1 || !heap_push(&heaps[k + 1], it)) { result = ABORT; break; }
        }
        x->pool_len = start;
        if (result != FAIL) break;
    }
done:
    for (int l = 0; l <= m + 1; l++) free(heaps[l].a);
    free(heaps); free(B);
    free(st.set); free(st.used); free(st.hash); free(st.parent); free(st.k);
    return result;
}

/* ---- set-up ---- */

static void ctx_free(Ctx *x) {
    free(x->t); free(x->earliest); free(x->pred); free(x->nsucc); free(x->dom); free(x->deadline);
    free(x->full); free(x->sinks); free(x->big); free(x->half);
    free(x->by_time); free(x->sizes); free(x->ps);
    for (int q = 0; q < 4; q++) free(x->w6[q]);
    free(x->zob); free(x->avail); free(x->S); free(x->reach); free(x->pool); free(x->mh); free(x->mset); free(x->mk);
    free(x->path); free(x->plan);
    free(x->lazy_avail); free(x->lazy_S); free(x->lazy_reach); free(x->used_at); free(x->hash_at);
    if (x->succ) for (int i = 0; i < x->n; i++) free(x->succ[i]);
    free(x->succ);
}

/* Run the decision search. Inputs are in internal order already. Returns FOUND/FAIL/ABORT. */
static int run(Ctx *x) {
    int n = x->n, W = x->W, m = x->m, c = x->c;
    for (int i = 0; i < n; i++) if (x->t[i] > c) return FAIL;
    if (x->total > (long long)m * c) return FAIL;
    x->idle_budget = (long long)m * c - x->total;
    x->by_time = malloc((n + 1) * sizeof(int));
    x->sizes = malloc((n + 1) * sizeof(int));
    x->ps = malloc((n + 2) * sizeof(long long));
    if (!x->by_time || !x->sizes || !x->ps) return ABORT;
    for (int i = 0; i < n; i++) {  /* insertion sort, longest first */
        int q = i;
        while (q > 0 && x->t[x->by_time[q - 1]] < x->t[i]) { x->by_time[q] = x->by_time[q - 1]; q--; }
        x->by_time[q] = i;
    }
    x->full = calloc(W, sizeof(word));
    x->sinks = calloc(W, sizeof(word));
    x->big = calloc(W, sizeof(word)); x->half = calloc(W, sizeof(word));
    for (int q = 0; q < 4; q++) x->w6[q] = calloc(W, sizeof(word));
    x->zob = malloc(n * sizeof(uint64_t) + 8);
    x->avail = calloc((size_t)(n + 2) * W, sizeof(word));
    x->S = calloc(W, sizeof(word));
    x->reach = malloc((n + 2) * sizeof(long long));
    x->path = calloc((size_t)(m + 2) * W, sizeof(word));
    x->plan = calloc((size_t)(m + 1) * W, sizeof(word));
    x->mcap = 1 << 16;
    x->mh = calloc(x->mcap, sizeof(uint64_t));
    x->mset = malloc(x->mcap * W * sizeof(word));
    x->mk = malloc(x->mcap * sizeof(int));
    if (!x->full || !x->sinks || !x->big || !x->half || !x->w6[0] || !x->w6[1] || !x->w6[2] || !x->w6[3] || !x->zob || !x->avail || !x->S || !x->reach || !x->path
        || !x->plan || !x->mh || !x->mset || !x->mk) return ABORT;
    uint64_t seed = 0x5EEDULL;
    for (int i = 0; i < n; i++) {
        long long ti = x->t[i];
        SET(x->full, i);
        if (x->nsucc[i] == 0) SET(x->sinks, i);
        if (2 * ti > c) SET(x->big, i);
        else if (2 * ti == c) SET(x->half, i);
        if (3 * ti > 2 * c) SET(x->w6[0], i);
        else if (3 * ti == 2 * c) SET(x->w6[1], i);
        else if (3 * ti > c) SET(x->w6[2], i);
        else if (3 * ti == c) SET(x->w6[3], i);
        do x->zob[i] = splitmix(&seed); while (x->zob[i] == 0);
    }
    /* transitive closures (internal order is topological) */
    word *allp = calloc((size_t)n * W, sizeof(word)), *alls = calloc((size_t)n * W, sizeof(word));
    x->earliest = malloc(n * sizeof(int));
    int *latest = malloc(n * sizeof(int));
    x->dom = calloc((size_t)n * W, sizeof(word));
    x->deadline = calloc((size_t)(m + 2) * W, sizeof(word));
    if (!allp || !alls || !x->earliest || !latest || !x->dom || !x->deadline) {
        free(allp); free(alls); free(latest); return ABORT;
    }
    for (int i = 0; i < n; i++) {
        word *pi = allp + (size_t)i * W;
        const word *di = x->pred + (size_t)i * W;
        for (int p = 0; p < i; p++)
            if (BIT(di, p)) {
                for (int v = 0; v < W; v++) pi[v] |= allp[(size_t)p * W + v];
                SET(pi, p);
            }
    }
    for (int i = n - 1; i >= 0; i--) {
        word *si = alls + (size_t)i * W;
        for (int q = 0; q < x->nsucc[i]; q++) {
            int s = x->succ[i][q];
            for (int v = 0; v < W; v++) si[v] |= alls[(size_t)s * W + v];
            SET(si, s);
        }
    }
    word *tmp = malloc(W * sizeof(word));
    int result = FAIL;
    for (int i = 0; i < n; i++) {
        memcpy(tmp, allp + (size_t)i * W, W * sizeof(word));
        SET(tmp, i);
        x->earliest[i] = bin_lb(x, tmp, 0);
        memcpy(tmp, alls + (size_t)i * W, W * sizeof(word));
        SET(tmp, i);
        latest[i] = m + 1 - bin_lb(x, tmp, 0);
        if (x->earliest[i] < 1) x->earliest[i] = 1;
        if (x->earliest[i] > latest[i]) goto out; /* FAIL: window empty */
        for (int k = latest[i] < 1 ? 1 : latest[i]; k <= m + 1; k++) SET(x->deadline + (size_t)k * W, i);
    }
    /* Jackson dominance: i dominates j when t_i >= t_j and succ*(i) >= succ*(j), ties by index */
    for (int j = 0; j < n; j++) {
        const word *sj = alls + (size_t)j * W;
        for (int i = 0; i < n; i++) {
            if (i == j || x->t[i] < x->t[j]) continue;
            const word *si = alls + (size_t)i * W;
            int sup = 1, eq = 1;
            for (int v = 0; v < W; v++) {
                if (sj[v] & ~si[v]) { sup = 0; break; }
                if (sj[v] != si[v]) eq = 0;
            }
            if (!sup) continue;
            if (x->t[i] == x->t[j] && eq && i > j) continue;
            SET(x->dom + (size_t)j * W, i);
        }
    }
    if (x->strategy == 2) {
        size_t per = (size_t)(n + 2) * W;
        x->lazy_avail = malloc((size_t)(m + 2) * per * sizeof(word));
        x->lazy_S = malloc((size_t)(m + 2) * W * sizeof(word));
        x->lazy_reach = malloc((size_t)(m + 2) * (n + 2) * sizeof(long long));
        x->used_at = malloc((m + 2) * sizeof(long long));
        x->hash_at = malloc((m + 2) * sizeof(uint64_t));
        if (!x->lazy_avail || !x->lazy_S || !x->lazy_reach || !x->used_at || !x->hash_at) { result = ABORT; goto out; }
        word *avail0 = x->avail, *S0 = x->S;
        long long *reach0 = x->reach;
        result = station_lazy(x, 1, 0, 0x9E3779B97F4A7C15ULL);
        x->avail = avail0; x->S = S0; x->reach = reach0;  /* freed by ctx_free */
    } else {
        result = x->strategy == 1 ? best_first(x) : station(x, 1, 0, 0x9E3779B97F4A7C15ULL);
    }
    if (x->aborted && result != FOUND) result = ABORT;
out:
    free(allp); free(alls); free(latest); free(tmp);
    return result;
}

/* ---- Python binding ---- */

PyDoc_STRVAR(feasible_doc,
"feasible(times, preds, order, c, m, time_limit, stop=None, node_limit=0, memory_mb=1024,\n"
"         strategy=0)\n"
"-> (status, stations, nodes)\n\n"
"times[i], preds[i] (direct predecessors) in the caller's numbering; order: a topological\n"
"order (the search's priority). status is 1 (feasible: stations lists tasks per station, in\n"
"order), 0 (proved infeasible) or -1 (time, node or memory limit, or stop[0] set).\n"
"strategy: 0 depth-first (fullest loads first), 1 cyclic best-first, 2 lazy depth-first\n"
"(loads followed as enumerated); all three are complete.");

static PyObject *py_feasible(PyObject *self, PyObject *args, PyObject *kw) {
    static char *names[] = {"times", "preds", "order", "c", "m", "time_limit", "stop", "node_limit", "memory_mb",
                            "strategy", NULL};
    PyObject *times_o, *preds_o, *order_o, *stop_o = Py_None;
    int c, m;
    double time_limit;
    long long node_limit = 0;
    long long memory_mb = 1024;
    int strategy = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OOOiid|OLLi", names, &times_o, &preds_o, &order_o, &c, &m,
                                     &time_limit, &stop_o, &node_limit, &memory_mb, &strategy))
        return NULL;
    Ctx x;
    memset(&x, 0, sizeof x);
    int *times = NULL, *order = NULL, *rank = NULL;
    Py_ssize_t n, n2;
    Py_buffer stopbuf = {0};
    int have_stop = 0;
    PyObject *result = NULL;
    if (!int_list(times_o, &times, &n)) return NULL;
    if (!int_list(order_o, &order, &n2)) { free(times); return NULL; }
    if (n2 != n || PySequence_Size(preds_o) != n) {
        PyErr_SetString(PyExc_ValueError, "times, preds and order must have the same length");
        goto fail;
    }
    if (c <= 0 || m < 0) { PyErr_SetString(PyExc_ValueError, "c must be positive and m non-negative"); goto fail; }
    x.n = (int)n;
    x.W = (int)((n + 63) / 64);
    if (x.W == 0) x.W = 1;
    x.c = c;
    x.m = m;
    rank = malloc((n ? n : 1) * sizeof(int));
    for (Py_ssize_t i = 0; i < n; i++) rank[i] = -1;
    for (Py_ssize_t r = 0; r < n; r++) {
        if (order[r] < 0 || order[r] >= n || rank[order[r]] != -1) {
            PyErr_SetString(PyExc_ValueError, "order must be a permutation of the tasks");
            goto fail;
        }
        rank[order[r]] = (int)r;
    }
    x.t = malloc((n ? n : 1) * sizeof(int));
    x.pred = calloc((size_t)(n ? n : 1) * x.W, sizeof(word));
    x.succ = calloc(n ? n : 1, sizeof(int *));
    x.nsucc = calloc(n ? n : 1, sizeof(int));
    for (Py_ssize_t i = 0; i < n; i++) {
        x.t[rank[i]] = times[i];
        x.total += times[i];
        if (times[i] < 0) { PyErr_SetString(PyExc_ValueError, "task times must be non-negative"); goto fail; }
    }
    for (Py_ssize_t j = 0; j < n; j++) {
        PyObject *pj = PySequence_GetItem(preds_o, j);
        if (!pj) goto fail;
        int *pl; Py_ssize_t np;
        int ok = int_list(pj, &pl, &np);
        Py_DECREF(pj);
        if (!ok) goto fail;
        for (Py_ssize_t q = 0; q < np; q++) {
            int i = pl[q];
            if (i < 0 || i >= n || rank[i] >= rank[j]) {
                free(pl);
                PyErr_SetString(PyExc_ValueError, "order must be topological and predecessors in range");
                goto fail;
            }
            word *pr = x.pred + (size_t)rank[j] * x.W;
            if (!BIT(pr, rank[i])) { SET(pr, rank[i]); x.nsucc[rank[i]]++; }
        }
        free(pl);
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        x.succ[i] = malloc((x.nsucc[i] ? x.nsucc[i] : 1) * sizeof(int));
        x.nsucc[i] = 0;
    }
    for (int j = 0; j < x.n; j++)
        for (int i = 0; i < j; i++)
            if (BIT(x.pred + (size_t)j * x.W, i)) x.succ[i][x.nsucc[i]++] = j;
    if (stop_o != Py_None) {
        if (PyObject_GetBuffer(stop_o, &stopbuf, PyBUF_SIMPLE) < 0) goto fail;
        have_stop = 1;
        if (stopbuf.len < 1) { PyErr_SetString(PyExc_ValueError, "stop must hold at least one byte"); goto fail; }
        x.stop = (volatile const char *)stopbuf.buf;
    }
    x.node_limit = node_limit;
    if (strategy < 0 || strategy > 2) { PyErr_SetString(PyExc_ValueError, "strategy must be 0, 1 or 2"); goto fail; }
    x.strategy = strategy;
    x.pool_max = (size_t)(memory_mb > 0 ? memory_mb : 1024) * (1 << 20) / sizeof(word) / 2;
    x.mmax = (size_t)(memory_mb > 0 ? memory_mb : 1024) * (1 << 20) / 2 / ((x.W + 2) * sizeof(word));
    int status;
    Py_BEGIN_ALLOW_THREADS
    x.deadline_time = now() + time_limit;
    status = run(&x);
    Py_END_ALLOW_THREADS
    PyObject *plan = Py_None;
    Py_INCREF(Py_None);
    if (status == FOUND) {
        Py_DECREF(plan);
        plan = PyList_New(0);
        for (int k = 0; k < m && plan; k++) {
            PyObject *st = PyList_New(0);
            const word *s = x.plan + (size_t)k * x.W;
            for (int r = 0; r < x.n; r++)
                if (BIT(s, r)) {
                    PyObject *v = PyLong_FromLong(order[r]);
                    PyList_Append(st, v);
                    Py_DECREF(v);
                }
            PyList_Append(plan, st);
            Py_DECREF(st);
        }
    }
    result = Py_BuildValue("(iNL)", status == FOUND ? 1 : status == FAIL ? 0 : -1, plan, x.nodes);
fail:
    if (have_stop) PyBuffer_Release(&stopbuf);
    ctx_free(&x);
    free(times); free(order); free(rank);
    return result;
}

static PyMethodDef methods[] = {
    {"feasible", (PyCFunction)(void (*)(void))py_feasible, METH_VARARGS | METH_KEYWORDS, feasible_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_bbr", "Compiled SALBP feasibility search.", -1, methods};

PyMODINIT_FUNC PyInit__bbr(void) { return PyModule_Create(&module); }
