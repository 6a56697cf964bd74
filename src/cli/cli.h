/* Command line plumbing shared by every command: option tables, --set, --json, --help, messages. */
#ifndef WS_CLI_H
#define WS_CLI_H

#include <stdio.h>

#include "wagonsim/error.h"
#include "wagonsim/units.h"

#define CLI_MAX_POS 16
#define CLI_MAX_SETS 128
/* Why a run has no steady window (ws_run_steady_window gave NaN, or the run's clock start and end
 * left it no room: sim/run.c): for run and compare. The whole rule, so that the user can see what to
 * lengthen. */
#define NO_WINDOW_WHY "no room for it: it starts 30 m after the whole wagon is in the longest circular curve, or " \
                      "on track without a curve 30 m after the start, and no earlier than 30 m after where the clock " \
                      "starts after the settling; it ends where the leading wheelset leaves that curve, or where the " \
                      "run ends at the track's end or run.duration if that is earlier"

/* One option of a command. Exactly one of value/flag is set. */
typedef struct cli_opt {
    const char *name;    /* e.g. "--json" or "-o" */
    const char *metavar; /* argument name for help ("DIR"); NULL for a flag */
    const char *help;    /* one line */
    const char **value;  /* receives the argument (last one wins) */
    int *flag;           /* set to 1 when the flag is given */
} cli_opt;

/* What every command shares. */
typedef struct cli_common {
    const char *pos[CLI_MAX_POS]; /* positional arguments */
    int npos;
    const char *sets[CLI_MAX_SETS]; /* --set key=value, in order */
    int nsets;
    int json;                     /* --json given (only where the command takes it) */
    int help;                     /* --help given */
} cli_common;

/* A command: name, one-line summary, usage line, and its entry point. */
typedef struct cli_command {
    const char *name;
    const char *summary;
    int (*run)(int argc, char **argv);
} cli_command;

/* Parses argv[1..] of a command (argv[0] is the command name). Takes --set (when takes_set) and
 * --json (when takes_json) itself. Returns WS_OK, or WS_EINPUT after printing a message. */
int cli_parse(const char *cmd, int argc, char **argv, const cli_opt *opts, int nopts, int takes_set,
              int takes_json, cli_common *c);

/* Prints "usage" and the option table of a command to stdout. */
void cli_print_help(const char *cmd, const char *usage, const char *about, const cli_opt *opts,
                    int nopts, int takes_set, int takes_json);

/* Parses a quantity given to an option; on error prints "wagonsim CMD: OPT: ..." and returns 2. */
int cli_quantity(const char *cmd, const char *opt, const char *text, ws_dim dim, double *out);

/* A quantity given to an option, finite and in lo..hi (SI; CLI_GT / CLI_LT make a bound
 * exclusive): "wagonsim: CMD: OPT: 'text' is out of range: allowed ...", exit 2, as the scenario
 * keys say it. Keeps *out when text is NULL. */
#define CLI_GT 1u /* value > lo */
#define CLI_LT 2u /* value < hi */
int cli_quantity_in(const char *cmd, const char *opt, const char *text, ws_dim dim, double lo, double hi, unsigned flags,
                    double *out);

/* The up-front check of an output (ws_output_check): "wagonsim CMD: OPT: path: reason", exit 2. */
int cli_output(const char *cmd, const char *opt, const char *path, int dir, const char *const *inputs, int n);

/* The same against the files a loaded scenario was read from (scenario, vehicle asset, profile
 * files) and one more input (extra, may be NULL). */
struct ws_scenario;
int cli_output_scenario(const char *cmd, const char *opt, const char *path, int dir, const struct ws_scenario *s,
                        const char *extra);

/* Checks n values (SI) of option opt with the range of scenario key `key`, by setting each on a
 * copy of s: "wagonsim: CMD OPT: key: 'v' is out of range: allowed ...", exit 2. */
int cli_values_as_key(const char *cmd, const char *opt, const struct ws_scenario *s, const char *key, const double *v, int n);

/* An integer option in lo..hi, parsed whole with overflow checks ("4294967297" is no 1):
 * "wagonsim: CMD: OPT 'text': expected an integer lo..hi", exit 2. cli_int_pair: two of them
 * around sep ("K/N", "WxH"; form names it in the message). */
int cli_int(const char *cmd, const char *opt, const char *text, long lo, long hi, long *out);
int cli_int_pair(const char *cmd, const char *opt, const char *text, char sep, const char *form, long lo, long hi,
                 long *a, long *b);

/* Sets handler for the signals that stop a run or a sweep cleanly (the log or the finished cases
 * kept, exit 128 + N): SIGINT, SIGTERM, SIGHUP (terminal closed), SIGQUIT; a HUP or QUIT that
 * the parent ignores (nohup) stays ignored. SIG_DFL restores. */
void cli_signals(void (*handler)(int));

/* Prints "wagonsim: msg" to stderr and returns code (for `return cli_fail(...)`). */
int cli_fail(const ws_error *e);
int cli_failf(int code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The assessment's output (cmd_assess.c), shared with run --assess: a JSON object under key (NULL
 * at top level or in an array) and the text table for the log named what. */
struct ws_json;
struct ws_standard;
struct ws_assess_opts;
struct ws_assess_result;
/* How the run behind a summary or an assessment ended, which decides its verdicts (cli_verdict). */
typedef struct cli_end {
    int finished;        /* 1: it reached its end */
    const char *cause;   /* a failed run's cause ("flange climb", "wheel lift", ...: ws_data_cause), or
                            NULL (finished, stopped or incomplete) */
    int onset;           /* 1: a failed run's samples were taken up to the failure's onset only */
} cli_end;
/* The index a failure belongs to (enum ws_assess_index): a flange climb Q/P's (and Nadal's), a wheel
 * lift and a roll-over dP/P's, a wheelset pushed off the rail H's; -1 for a divergence or none. */
int cli_failure_index(const char *cause);
/* The verdict on one index (WS_IDX_N: Nadal's check): "ok" / "over" for a finished run, and for a
 * failed run's indices up to its onset, except the failure's own index: "failed"; "none" without a
 * limit; "n/a" for a run that stopped, did not finish, or diverged (or without an onset: its last
 * samples may be the divergence itself). */
const char *cli_verdict(const cli_end *e, int index, double value, double limit);
void cli_assess_json(struct ws_json *j, const char *key, const struct ws_standard *st,
                     const struct ws_assess_opts *o, const struct ws_assess_result *r, const cli_end *e);
void cli_assess_print(const char *what, const struct ws_standard *st, const struct ws_assess_opts *o,
                      const struct ws_assess_result *r, const cli_end *e);

/* The sides by name (cli_side.c): the outer rail of the scenario's curve (left in a right-hand
 * curve and on tangent track), and a lateral offset (m, + left) in words with both names: "86 mm to
 * the right, towards the inner rail" ("centred (within 0.5 mm)"; on tangent track left/right only). */
int cli_outer_is_left(const struct ws_scenario *s);
const char *cli_outer_name(const struct ws_scenario *s);
const char *cli_inner_name(const struct ws_scenario *s);
void cli_lateral_text(const struct ws_scenario *s, double y_left, char *b, size_t n);
/* A roll (+ left side up, rad) in words by the side it lowers: "7.0 mrad, left (outer) side down". */
void cli_roll_text(const struct ws_scenario *s, double roll_left_up, char *b, size_t n);

/* Limits and the service envelope (cli_limits.c). */
struct ws_case_limits;
struct ws_scenario;
/* The --standard option every limit-using command takes (default gb5599). */
#define CLI_STANDARD_OPT(var) {"--standard", "NAME|FILE", "limits of gb5599 or en14363 (assets/standards/), or a .yaml file (default gb5599)", &(var), NULL}
/* The limits as a JSON object under key: standard, radius, speed, axle_load, QP, dPP, H (null: none). */
void cli_limits_json(struct ws_json *j, const char *key, const struct ws_case_limits *l);
/* Warnings on stderr (not refusals) where the scenario is outside the vehicle's service envelope:
 * speed above its largest, load above its capacity, the loaded wagon's gravity centre above the
 * loading rules' height limit; each value also in the unit a user likely meant. */
void cli_plausibility(const char *cmd, const struct ws_scenario *s);
/* The same for a speed alone (advise's and map's speed lists). */
void cli_plausible_speed(const char *cmd, const struct ws_scenario *s, double v);
/* The warning for a step above 1 ms on compliant rails (run, advise, sweep: the commands that step). */
void cli_plausible_step(const char *cmd, const struct ws_scenario *s);

/* The gnuplot palette command of every |UN| map (map, plot of sweeps): close to viridis
 * (perceptually uniform), drawn over 0 .. the dP/P limit (cmd_map.c). */
const char *cli_viridis(void);

/* The wheelset geometry options shared by contact and conicity, as text. */
typedef struct cli_geom_text {
    const char *wheel, *rail;          /* profile names or files */
    const char *incl, *gauge, *b2b;    /* rail inclination, gauge, back-to-back distance */
    const char *radius, *radius_opt;   /* nominal rolling radius and the option's name */
} cli_geom_text;
/* Their defaults (S1002 on UIC60 at 1:40, 1435 mm gauge, 1360 mm back to back) and the option-table
 * rows that set them in g, one place for both commands; the radius's row is each command's own (its
 * option's name and default differ). */
#define CLI_GEOM_TEXT(r0, r0_opt) \
    {.wheel = "s1002", .rail = "uic60", .incl = "1/40", .gauge = "1435mm", .b2b = "1360mm", .radius = (r0), .radius_opt = (r0_opt)}
#define CLI_GEOM_OPTS(g)                                                                                                          \
    {"--wheel", "NAME|FILE", "wheel profile (s1002, lm-approx, cone:G, a .txt/.prw file); default s1002", &(g).wheel, NULL},       \
        {"--rail", "NAME|FILE", "rail profile (uic60, uic60-gensys, chn60, 60n, chn60-approx, knife, a .txt/.prr file); default uic60", \
         &(g).rail, NULL},                                                                                                        \
        {"--inclination", "ANGLE", "rail inclination, e.g. 1/40, 1/20, 0; default 1/40", &(g).incl, NULL},                          \
        {"--gauge", "LENGTH", "track gauge at 14 mm below the top of rail; default 1435mm", &(g).gauge, NULL},                       \
        {"--back-to-back", "LENGTH", "wheel back-to-back distance; default 1360mm", &(g).b2b, NULL}

/* Parses the geometry options into d (started from ws_geom_default) and loads both profiles.
 * Returns WS_OK, or the error code after printing a message naming the option or the file. */
struct ws_profile;
struct ws_geom_def;
int cli_wheel_rail(const char *cmd, const cli_geom_text *t, struct ws_geom_def *d, struct ws_profile **wp,
                   struct ws_profile **rp);

/* The commands (one file each in src/cli/). */
int cmd_show(int argc, char **argv);
int cmd_analytic(int argc, char **argv);
int cmd_map(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_track(int argc, char **argv);
int cmd_creep(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_contact(int argc, char **argv);

/* Subjects of `wagonsim bench SUBJECT` (table in cmd_bench.c; argv[0] is the subject name). */
int bench_creep(int argc, char **argv);
int bench_contact(int argc, char **argv);
int bench_run(int argc, char **argv);
int bench_sweep(int argc, char **argv);
int bench_study(int argc, char **argv);
int cmd_conicity(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_merge(int argc, char **argv);
int cmd_fit(int argc, char **argv);
int cmd_assess(int argc, char **argv);
int cmd_clearance(int argc, char **argv);
int cmd_advise(int argc, char **argv);
int cmd_plot(int argc, char **argv);

#endif

#ifndef WS_CLI_RANGE
#define WS_CLI_RANGE
/* Parses "FROM:TO:STEP" (inclusive; STEP > 0) or "v1,v2,..." into vals (at most max). Each number
 * takes units of dimension dim. Prints a message and returns 2 on error. */
int cli_range(const char *cmd, const char *opt, const char *text, ws_dim dim, double *vals, int max,
              int *n);
#endif
