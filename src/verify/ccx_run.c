/* ccx_run.c — running CalculiX ccx 2.20 and reading what it prints (include/aems/verify.h):
 * find ccx on PATH, run one job in its folder, decide whether the run can be trusted, parse
 * the TOTALS=ONLY blocks of its .dat file. */
#include "file_read.h"
#include "aems/io.h"
#include "aems/verify.h"
#include "grow.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#define CCX_INSTALL_HINT "install the Debian package calculix-ccx " \
    "(sudo apt-get install -y calculix-ccx; make check does it as root)"

/* Whether `line` (not NUL-terminated, length n) contains `needle`. */
static int line_has(const char *line, size_t n, const char *needle)
{
    size_t k = strlen(needle);
    for (size_t i = 0; i + k <= n; i++)
        if (!memcmp(line + i, needle, k))
            return 1;
    return 0;
}

/* A ccx .dat number: ccx prints "NaN" and "Infinity" for undefined values. */
static int parse_number(const char **p, const char *end, double *out)
{
    const char *s = *p;
    while (s < end && (*s == ' ' || *s == '\t'))
        s++;
    if (s >= end || *s == '\n' || *s == '\r')
        return 0;
    char buf[64];
    size_t n = 0;
    while (s < end && !isspace((unsigned char)*s) && n + 1 < sizeof buf)
        buf[n++] = *s++;
    buf[n] = '\0';
    char *stop;
    errno = 0;
    double v = strtod(buf, &stop);
    if (stop == buf || *stop != '\0')
        return -1;
    *out = v;
    *p = s;
    return 1;
}

/* A cursor over the lines of a text, counting them (1-based once a line is read). */
typedef struct lines {
    const char *p, *end;
    long lineno;
} lines;

/* The next line of c as [*s, *eol) without its newline; 0 at the end of the text. */
static int next_line(lines *c, const char **s, const char **eol)
{
    if (c->p >= c->end)
        return 0;
    const char *nl = memchr(c->p, '\n', (size_t)(c->end - c->p));
    *s = c->p;
    *eol = nl ? nl : c->end;
    c->p = nl ? nl + 1 : c->end;
    c->lineno++;
    return 1;
}

/* Parse the .dat text: every "total <what> for set <NAME> and time <T>" header followed, after
 * blank lines, by one line of values. `what` keeps the words before any "(" ("force",
 * "volume", "mass", "mass moment of inertia", ...). */
int aems_ccx_dat_parse(const char *text, size_t len, aems_ccx_dat *out, aems_error *err)
{
    out->totals = NULL;
    out->n = 0;
    size_t cap = 0;
    lines c = {text, text + len, 0};
    const char *s, *eol;
    while (next_line(&c, &s, &eol)) {
        while (s < eol && *s == ' ')
            s++;
        const char *forset = NULL;
        for (const char *q = s; q + 9 <= eol; q++)
            if (!memcmp(q, " for set ", 9)) {
                forset = q;
                break;
            }
        if ((size_t)(eol - s) > 6 && !memcmp(s, "total ", 6) && forset) {
            aems_ccx_total t;
            memset(&t, 0, sizeof t);
            size_t wn = (size_t)(forset - (s + 6));
            /* "force (fx,fy,fz)" -> "force" */
            const char *paren = memchr(s + 6, '(', wn);
            if (paren)
                wn = (size_t)(paren - (s + 6));
            while (wn > 0 && s[6 + wn - 1] == ' ')
                wn--;
            if (wn >= sizeof t.what)
                wn = sizeof t.what - 1;
            memcpy(t.what, s + 6, wn);
            const char *name = forset + 9;
            const char *q = name;
            while (q < eol && *q != ' ')
                q++;
            size_t nn = (size_t)(q - name);
            if (nn >= sizeof t.set)
                nn = sizeof t.set - 1;
            memcpy(t.set, name, nn);
            t.time = NAN;
            const char *tm = NULL;
            for (const char *r = q; r + 6 <= eol; r++)
                if (!memcmp(r, " time ", 6)) {
                    tm = r + 6;
                    break;
                }
            if (tm) {
                double v;
                if (parse_number(&tm, eol, &v) == 1)
                    t.time = v;
            }
            /* the values: the next non-blank line */
            const char *v, *veol;
            int found = 0;
            while (next_line(&c, &v, &veol)) {
                const char *w = v;
                while (w < veol && isspace((unsigned char)*w))
                    w++;
                if (w == veol)
                    continue;
                int k;
                while (t.n < 6 && (k = parse_number(&w, veol, &t.v[t.n])) == 1)
                    t.n++;
                if (t.n == 0) {
                    aems_ccx_dat_free(out);
                    return aems_error_set(err, AEMS_EPARSE,
                                          "line %ld: set %s: expected the values of "
                                          "'total %s', found '%.*s'",
                                          c.lineno, t.set, t.what, (int)(veol - v), v);
                }
                found = 1;
                break;
            }
            if (!found) {
                aems_ccx_dat_free(out);
                return aems_error_set(err, AEMS_EPARSE,
                                      "set %s: 'total %s' has no value line (file cut?)",
                                      t.set, t.what);
            }
            aems_ccx_total *grown = grow_array(out->totals, &cap, out->n, sizeof *grown, 16);
            if (!grown) {
                aems_ccx_dat_free(out);
                return aems_error_set(err, AEMS_ENOMEM, "out of memory");
            }
            out->totals = grown;
            out->totals[out->n++] = t;
        }
    }
    return AEMS_OK;
}

void aems_ccx_dat_free(aems_ccx_dat *d)
{
    if (!d)
        return;
    free(d->totals);
    d->totals = NULL;
    d->n = 0;
}

const aems_ccx_total *aems_ccx_dat_find(const aems_ccx_dat *d, const char *what,
                                        const char *set)
{
    const aems_ccx_total *hit = NULL;
    for (size_t i = 0; i < d->n; i++)
        if (!strcmp(d->totals[i].what, what) && !strcasecmp(d->totals[i].set, set))
            hit = &d->totals[i];
    return hit;
}

int aems_ccx_run_accepted(int exit_status, const char *stdout_text, long dat_size_bytes,
                          char *why, size_t why_size)
{
    char dummy[8];
    if (!why) {
        why = dummy;
        why_size = sizeof dummy;
    }
    why[0] = '\0';
    if (exit_status != 0) {
        snprintf(why, why_size, "ccx exited with status %d", exit_status);
        return 0;
    }
    const char *text = stdout_text ? stdout_text : "";
    /* The first offending line, quoted, so the analyst sees what ccx said. */
    const char *p = text;
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t n = eol ? (size_t)(eol - p) : strlen(p);
        if (line_has(p, n, "*ERROR")) {
            snprintf(why, why_size, "ccx reported an error: %.*s", (int)(n > 200 ? 200 : n), p);
            return 0;
        }
        if (line_has(p, n, "cannot be inter")) {
            snprintf(why, why_size, "ccx warned that a value cannot be interpolated: %.*s",
                     (int)(n > 200 ? 200 : n), p);
            return 0;
        }
        p += n + (eol ? 1 : 0);
    }
    if (!strstr(text, "Job finished")) {
        snprintf(why, why_size, "ccx did not print 'Job finished' (the run stopped early)");
        return 0;
    }
    if (dat_size_bytes <= 0) {
        snprintf(why, why_size, "ccx wrote an empty or no .dat file (no output requests ran)");
        return 0;
    }
    return 1;
}

int aems_ccx_find(char *path, size_t size, aems_error *err)
{
    const char *env = getenv("PATH");
    if (!env || !*env)
        env = "/usr/local/bin:/usr/bin:/bin";
    const char *p = env;
    while (1) {
        const char *colon = strchr(p, ':');
        size_t n = colon ? (size_t)(colon - p) : strlen(p);
        char cand[4096];
        if (n == 0)
            snprintf(cand, sizeof cand, "./ccx");
        else
            snprintf(cand, sizeof cand, "%.*s/ccx", (int)n, p);
        struct stat st;
        if (stat(cand, &st) == 0 && S_ISREG(st.st_mode) && access(cand, X_OK) == 0) {
            if (strlen(cand) >= size)
                return aems_error_set(err, AEMS_EINVAL, "ccx path too long: %s", cand);
            memcpy(path, cand, strlen(cand) + 1);
            return AEMS_OK;
        }
        if (!colon)
            break;
        p = colon + 1;
    }
    return aems_error_set(err, AEMS_ENOTFOUND,
                          "CalculiX 'ccx' not found on PATH; " CCX_INSTALL_HINT);
}

/* ccx's .dat of a verification deck is a few MB at most */
#define CCX_DAT_MAX (256u << 20)

/* Read a whole file (aems_file_read: a regular file of at most CCX_DAT_MAX bytes);
 * *size_out = -1 when it does not exist. */
static int read_file(const char *path, char **data, long *size_out, aems_error *err)
{
    size_t len;
    aems_read_info info;
    *size_out = -1;
    aems_read_status st = aems_file_read(path, CCX_DAT_MAX, data, &len, &info);
    if (st == AEMS_READ_OK) {
        *size_out = (long)len;
        return AEMS_OK;
    }
    if (st == AEMS_READ_CANNOT_OPEN && info.errnum == ENOENT)
        return AEMS_OK;
    char why[160];
    aems_read_reason(st, &info, CCX_DAT_MAX, why, sizeof why);
    return aems_error_set(err, st == AEMS_READ_NO_MEMORY ? AEMS_ENOMEM : AEMS_EIO, "%s: %s",
                          path, why);
}

/* Run ccx -i job in dir; collect its merged stdout and stderr; *exit_status is its exit
 * status (-1 when killed by a signal, whose number is then *term_signal, else 0). */
static int spawn_ccx(const char *ccx, const char *dir, const char *job, char **log,
                     size_t *log_len, int *exit_status, int *term_signal, aems_error *err)
{
    *exit_status = -1;
    *term_signal = 0;
    *log = NULL;
    *log_len = 0;
    int fd[2];
    if (pipe(fd) != 0)
        return aems_error_set(err, AEMS_EIO, "ccx: pipe: %s", strerror(errno));
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        close(fd[0]);
        close(fd[1]);
        return aems_error_set(err, AEMS_EIO, "ccx: fork: %s", strerror(errno));
    }
    if (pid == 0) {
        close(fd[0]);
        if (dup2(fd[1], STDOUT_FILENO) < 0 || dup2(fd[1], STDERR_FILENO) < 0)
            _exit(126);
        close(fd[1]);
        /* ccx never needs input: a prompt must not wait on the caller's terminal */
        int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0) {
            dup2(devnull, STDIN_FILENO);
            close(devnull);
        }
        if (chdir(dir) != 0) {
            fprintf(stderr, "*ERROR aems: cannot enter %s: %s\n", dir, strerror(errno));
            _exit(126);
        }
        /* one thread: the machine is shared and the decks are small */
        setenv("OMP_NUM_THREADS", "1", 1);
        execl(ccx, "ccx", "-i", job, (char *)NULL);
        fprintf(stderr, "*ERROR aems: cannot run %s: %s\n", ccx, strerror(errno));
        _exit(127);
    }
    close(fd[1]);
    size_t cap = 16384, n = 0;
    char *buf = malloc(cap + 1);
    int rc = AEMS_OK;
    for (;;) {
        if (buf && n == cap) {
            char *g = realloc(buf, 2 * cap + 1);
            if (!g) {
                free(buf);
                buf = NULL;
            } else {
                buf = g;
                cap *= 2;
            }
        }
        char sink[4096];
        ssize_t got = buf ? read(fd[0], buf + n, cap - n) : read(fd[0], sink, sizeof sink);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            break;
        if (buf)
            n += (size_t)got;
    }
    close(fd[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            rc = aems_error_set(err, AEMS_EIO, "ccx: waitpid: %s", strerror(errno));
            break;
        }
    }
    if (!buf) {
        return rc == AEMS_OK ? aems_error_set(err, AEMS_ENOMEM, "ccx: out of memory for its "
                                              "output") : rc;
    }
    buf[n] = '\0';
    *log = buf;
    *log_len = n;
    if (rc != AEMS_OK)
        return rc;
    *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    *term_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return AEMS_OK;
}

int aems_ccx_run(const char *ccx, const char *dir, const char *job, aems_ccx_dat *out,
                 aems_error *err)
{
    out->totals = NULL;
    out->n = 0;
    char inp[4096], dat[4096], logp[4096];
    snprintf(inp, sizeof inp, "%s/%s.inp", dir, job);
    snprintf(dat, sizeof dat, "%s/%s.dat", dir, job);
    snprintf(logp, sizeof logp, "%s/%s.log", dir, job);
    if (access(inp, R_OK) != 0)
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: %s (the deck named in %s)", inp,
                              strerror(errno), AEMS_VERIFY_MANIFEST);
    /* A .dat left by an earlier run would be read as this run's result if ccx stopped
     * early: remove it (it is ccx output, not an aems file). */
    if (unlink(dat) != 0 && errno != ENOENT)
        return aems_error_set(err, AEMS_EIO, "%s: cannot remove the old result: %s", dat,
                              strerror(errno));
    char *log = NULL;
    size_t log_len = 0;
    int st = -1, sig = 0;
    int rc = spawn_ccx(ccx, dir, job, &log, &log_len, &st, &sig, err);
    if (rc != AEMS_OK) {
        free(log);
        return rc;
    }
    rc = aems_atomic_write(logp, log, log_len, err);
    if (rc != AEMS_OK) {
        free(log);
        return rc;
    }
    char *dtext = NULL;
    long dsize = -1;
    rc = read_file(dat, &dtext, &dsize, err);
    if (rc != AEMS_OK) {
        free(log);
        return rc;
    }
    char why[512];
    int ok = aems_ccx_run_accepted(st, log, dsize, why, sizeof why);
    free(log);
    /* A killed ccx is most often the kernel's out-of-memory killer on a fine mesh (the mass
     * deck needs about 45 kB per shell): say so instead of "status -1". */
    if (sig > 0)
        snprintf(why, sizeof why, "ccx was killed by signal %d (%s)%s", sig, strsignal(sig),
                 sig == SIGKILL ? ": out of memory? a coarser --element-size needs less" : "");
    if (!ok) {
        free(dtext);
        return aems_error_set(err, AEMS_ESOLVER, "%s.inp: run rejected: %s (see %s)", job, why,
                              logp);
    }
    rc = aems_ccx_dat_parse(dtext, (size_t)dsize, out, err);
    free(dtext);
    if (rc != AEMS_OK) {
        char msg[AEMS_ERROR_MSG_MAX];
        snprintf(msg, sizeof msg, "%s", err ? err->message : "");
        return aems_error_set(err, rc, "%s: %s", dat, msg);
    }
    return AEMS_OK;
}
