/* A minimal FMI 2.0 co-simulation importer in C, independent of fmpy: it shows that the FMU works with any
 * host that follows the standard headers (fmi2Functions.h and friends, vendored from fmpy 0.3.32's c-code
 * folder, see LICENSE-fmi2-headers.txt).
 *
 *   host [options] UNZIPDIR
 *
 * UNZIPDIR is an unzipped .fmu. The host reads UNZIPDIR/modelDescription.xml (fmiVersion, guid,
 * modelIdentifier, DefaultExperiment, and every ScalarVariable's name, valueReference and type), loads
 * UNZIPDIR/binaries/linux64/<modelIdentifier>.so with dlopen and runs the calling sequence of fmpy's
 * simulate_fmu: fmi2Instantiate (GUID from the XML, resources as a file:// URI), fmi2SetupExperiment (stop
 * time defined), the start values, fmi2EnterInitializationMode, fmi2ExitInitializationMode, a loop of
 * fmi2DoStep with the communication points start + n h (the last step shortened to land on the stop time,
 * as fmpy does), fmi2Terminate, fmi2FreeInstance. It writes CSV: time and the outputs, after
 * initialization and after every step, each double with %.17g (which round-trips exactly).
 *
 * Options:
 *   --stop T          stop time (default: DefaultExperiment stopTime)
 *   --step H          communication step (default: DefaultExperiment stepSize)
 *   --out FILE        CSV file (default: standard output)
 *   --output NAME     an output to record (Real or Integer), repeatable
 *                     (default: tip.x1, root.F1, rotor.speed, frame1.omega1)
 *   --set NAME=VALUE  a start value, set by the setter of the variable's type before initialization,
 *                     repeatable
 *   --guid GUID       pass this GUID to fmi2Instantiate instead of the XML's (to see it refused)
 *   --list-variables  print "name<TAB>valueReference<TAB>type" of every variable and the GUID, then exit
 *
 * Exit status: 0 on success, 1 when an FMI call fails (the function is named on stderr), 2 for a usage,
 * file or model-description error. The FMU's log messages go to stderr.
 */
#define _XOPEN_SOURCE 700 /* dlopen, realpath */

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define EXIT_FMI 1
#define EXIT_USAGE 2

/* ------------------------------------------------------------------------------------------------------ */
/* Errors of the host itself: print and exit. */

static void die(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fputs("host: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(EXIT_USAGE);
}

static void *xmalloc(size_t n) {
    void *p = malloc(n ? n : 1);
    if (!p) die("out of memory");
    return p;
}

static void *xrealloc(void *p, size_t n) {
    p = realloc(p, n ? n : 1);
    if (!p) die("out of memory");
    return p;
}

static char *xstrdup(const char *s) {
    size_t n = strlen(s) + 1;
    char *d = xmalloc(n);
    memcpy(d, s, n);
    return d;
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) die("cannot open %s: %s", path, strerror(errno));
    size_t cap = 1 << 16, len = 0;
    char *buf = xmalloc(cap);
    size_t got;
    while ((got = fread(buf + len, 1, cap - len - 1, f)) > 0) {
        len += got;
        if (cap - len - 1 == 0) buf = xrealloc(buf, cap *= 2);
    }
    if (ferror(f)) die("cannot read %s", path);
    fclose(f);
    buf[len] = '\0';
    return buf;
}

/* ------------------------------------------------------------------------------------------------------ */
/* A minimal XML scan: enough of XML 1.0 for a model description (tags, quoted attributes, the five named
 * entities and numeric character references, comments, processing instructions and CDATA skipped). It
 * does not validate; fmpy's validate_fmu does that in the Python suite. */

typedef struct {
    char *name;
    char *value;
} Attr;

typedef struct {
    char name[64];
    int closing;      /* </name> */
    int self_closing; /* <name/> */
    Attr *attrs;
    size_t n_attrs;
} Tag;

static void tag_clear(Tag *t) {
    for (size_t i = 0; i < t->n_attrs; i++) {
        free(t->attrs[i].name);
        free(t->attrs[i].value);
    }
    free(t->attrs);
    memset(t, 0, sizeof *t);
}

static const char *tag_attr(const Tag *t, const char *name) {
    for (size_t i = 0; i < t->n_attrs; i++)
        if (strcmp(t->attrs[i].name, name) == 0) return t->attrs[i].value;
    return NULL;
}

static size_t line_of(const char *doc, const char *p) {
    size_t line = 1;
    for (const char *q = doc; q < p; q++) line += *q == '\n';
    return line;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static int is_name_char(char c) {
    return c && !is_space(c) && c != '=' && c != '>' && c != '/' && c != '"' && c != '\'' && c != '<';
}

/* Appends the UTF-8 encoding of code point cp to out. */
static size_t put_utf8(char *out, unsigned long cp) {
    if (cp < 0x80) { out[0] = (char)cp; return 1; }
    if (cp < 0x800) { out[0] = (char)(0xC0 | (cp >> 6)); out[1] = (char)(0x80 | (cp & 0x3F)); return 2; }
    if (cp < 0x10000) {
        out[0] = (char)(0xE0 | (cp >> 12)); out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F)); return 3;
    }
    out[0] = (char)(0xF0 | (cp >> 18)); out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    out[2] = (char)(0x80 | ((cp >> 6) & 0x3F)); out[3] = (char)(0x80 | (cp & 0x3F)); return 4;
}

/* The attribute value [begin, end) with its references replaced. */
static char *decode(const char *doc, const char *begin, const char *end) {
    char *out = xmalloc((size_t)(end - begin) + 1), *o = out;
    for (const char *p = begin; p < end;) {
        if (*p != '&') { *o++ = *p++; continue; }
        const char *semi = memchr(p, ';', (size_t)(end - p));
        if (!semi) die("modelDescription.xml line %zu: '&' without ';'", line_of(doc, p));
        size_t n = (size_t)(semi - p - 1);
        const char *ent = p + 1;
        static const struct { const char *name; char c; } named[] = {
            {"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
        int done = 0;
        for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
            if (strlen(named[i].name) == n && strncmp(ent, named[i].name, n) == 0) { *o++ = named[i].c; done = 1; }
        if (!done && n >= 2 && ent[0] == '#') {
            char *stop;
            unsigned long cp = ent[1] == 'x' ? strtoul(ent + 2, &stop, 16) : strtoul(ent + 1, &stop, 10);
            if (stop != semi || cp == 0 || cp > 0x10FFFF)
                die("modelDescription.xml line %zu: bad character reference", line_of(doc, p));
            o += put_utf8(o, cp); /* never longer than the reference "&#...;" it replaces */
            done = 1;
        }
        if (!done) die("modelDescription.xml line %zu: unknown entity &%.*s;", line_of(doc, p), (int)n, ent);
        p = semi + 1;
    }
    *o = '\0';
    return out;
}

/* Reads the next tag at or after p into *t. Returns the position after it, or NULL at the end. */
static const char *next_tag(const char *doc, const char *p, Tag *t) {
    for (;;) {
        p = strchr(p, '<');
        if (!p) return NULL;
        const char *skip_to = NULL;
        if (strncmp(p, "<!--", 4) == 0) skip_to = "-->";
        else if (strncmp(p, "<![CDATA[", 9) == 0) skip_to = "]]>";
        else if (strncmp(p, "<?", 2) == 0) skip_to = "?>";
        else if (strncmp(p, "<!", 2) == 0) skip_to = ">";
        if (!skip_to) break;
        const char *q = strstr(p + 2, skip_to);
        if (!q) die("modelDescription.xml line %zu: unterminated markup", line_of(doc, p));
        p = q + strlen(skip_to);
    }
    const char *start = p++;
    memset(t, 0, sizeof *t);
    if (*p == '/') { t->closing = 1; p++; }
    size_t n = 0;
    while (is_name_char(*p)) {
        if (n + 1 >= sizeof t->name) die("modelDescription.xml line %zu: tag name too long", line_of(doc, p));
        t->name[n++] = *p++;
    }
    t->name[n] = '\0';
    if (n == 0) die("modelDescription.xml line %zu: '<' without a tag name", line_of(doc, start));
    for (;;) {
        while (is_space(*p)) p++;
        if (*p == '>') return p + 1;
        if (p[0] == '/' && p[1] == '>') { t->self_closing = 1; return p + 2; }
        if (!is_name_char(*p)) die("modelDescription.xml line %zu: malformed tag <%s", line_of(doc, p), t->name);
        const char *an = p;
        while (is_name_char(*p)) p++;
        const char *an_end = p;
        while (is_space(*p)) p++;
        if (*p != '=') die("modelDescription.xml line %zu: attribute without '='", line_of(doc, p));
        p++;
        while (is_space(*p)) p++;
        char quote = *p;
        if (quote != '"' && quote != '\'') die("modelDescription.xml line %zu: unquoted attribute", line_of(doc, p));
        const char *v = ++p;
        const char *v_end = strchr(v, quote);
        if (!v_end) die("modelDescription.xml line %zu: unterminated attribute value", line_of(doc, v));
        t->attrs = xrealloc(t->attrs, (t->n_attrs + 1) * sizeof *t->attrs);
        Attr *a = &t->attrs[t->n_attrs++];
        a->name = xmalloc((size_t)(an_end - an) + 1);
        memcpy(a->name, an, (size_t)(an_end - an));
        a->name[an_end - an] = '\0';
        a->value = decode(doc, v, v_end);
        p = v_end + 1;
    }
}

/* ------------------------------------------------------------------------------------------------------ */
/* The model description: what this host needs of it. */

typedef enum { T_NONE, T_REAL, T_INTEGER, T_BOOLEAN, T_STRING, T_ENUMERATION } VarType;
static const char *const TYPE_NAMES[] = {"?", "Real", "Integer", "Boolean", "String", "Enumeration"};

typedef struct {
    char *name;
    fmi2ValueReference vr;
    VarType type;
} Variable;

typedef struct {
    char *fmi_version, *guid, *model_identifier;
    int has_start, has_stop, has_step;
    double start, stop, step;
    Variable *vars;
    size_t n_vars;
} ModelDescription;

static double parse_double(const char *s, const char *what) {
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(x)) die("%s: %s is not a finite number", what, s);
    return x;
}

static VarType type_of(const char *name) {
    for (int k = T_REAL; k <= T_ENUMERATION; k++)
        if (strcmp(name, TYPE_NAMES[k]) == 0) return (VarType)k;
    return T_NONE;
}

static void read_model_description(const char *unzipdir, ModelDescription *md) {
    char path[PATH_MAX];
    if ((size_t)snprintf(path, sizeof path, "%s/modelDescription.xml", unzipdir) >= sizeof path) die("path too long");
    char *doc = read_file(path);
    memset(md, 0, sizeof *md);
    Tag t;
    Variable *open = NULL; /* the ScalarVariable whose type element is not read yet */
    for (const char *p = doc; (p = next_tag(doc, p, &t)) != NULL; tag_clear(&t)) {
        if (t.closing) {
            if (strcmp(t.name, "ScalarVariable") == 0) {
                if (open && open->type == T_NONE) die("variable %s has no type element", open->name);
                open = NULL;
            }
            continue;
        }
        if (strcmp(t.name, "fmiModelDescription") == 0) {
            const char *v = tag_attr(&t, "fmiVersion"), *g = tag_attr(&t, "guid");
            if (!v || !g) die("%s: fmiModelDescription lacks fmiVersion or guid", path);
            md->fmi_version = xstrdup(v);
            md->guid = xstrdup(g);
        } else if (strcmp(t.name, "CoSimulation") == 0) {
            const char *id = tag_attr(&t, "modelIdentifier");
            if (!id) die("%s: CoSimulation lacks modelIdentifier", path);
            md->model_identifier = xstrdup(id);
        } else if (strcmp(t.name, "DefaultExperiment") == 0) {
            const char *a;
            if ((a = tag_attr(&t, "startTime"))) { md->start = parse_double(a, "DefaultExperiment startTime"); md->has_start = 1; }
            if ((a = tag_attr(&t, "stopTime"))) { md->stop = parse_double(a, "DefaultExperiment stopTime"); md->has_stop = 1; }
            if ((a = tag_attr(&t, "stepSize"))) { md->step = parse_double(a, "DefaultExperiment stepSize"); md->has_step = 1; }
        } else if (strcmp(t.name, "ScalarVariable") == 0) {
            const char *name = tag_attr(&t, "name"), *vr = tag_attr(&t, "valueReference");
            if (!name || !vr) die("%s: a ScalarVariable lacks name or valueReference", path);
            char *end;
            errno = 0;
            unsigned long r = strtoul(vr, &end, 10);
            if (end == vr || *end || errno || r > 0xFFFFFFFFul || vr[0] == '-')
                die("%s: variable %s: bad valueReference %s", path, name, vr);
            md->vars = xrealloc(md->vars, (md->n_vars + 1) * sizeof *md->vars);
            open = &md->vars[md->n_vars++];
            open->name = xstrdup(name);
            open->vr = (fmi2ValueReference)r;
            open->type = T_NONE;
            if (t.self_closing) die("variable %s has no type element", name);
        } else if (open && open->type == T_NONE && type_of(t.name) != T_NONE) {
            open->type = type_of(t.name);
        }
    }
    free(doc);
    if (!md->fmi_version) die("%s: no fmiModelDescription element", path);
    if (strcmp(md->fmi_version, "2.0") != 0) die("%s: fmiVersion is %s, this host runs FMI 2.0", path, md->fmi_version);
    if (!md->model_identifier) die("%s: no CoSimulation element: the FMU does not support co-simulation", path);
}

static const Variable *find_variable(const ModelDescription *md, const char *name) {
    for (size_t i = 0; i < md->n_vars; i++)
        if (strcmp(md->vars[i].name, name) == 0) return &md->vars[i];
    die("the model description has no variable named %s", name);
    return NULL;
}

/* ------------------------------------------------------------------------------------------------------ */
/* The FMU's functions, loaded with dlopen/dlsym and typed by the standard header's function types. */

typedef struct {
    void *lib;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2DoStepTYPE *DoStep;
} Fmi2;

static void *symbol(void *lib, const char *name) {
    dlerror();
    void *p = dlsym(lib, name);
    const char *err = dlerror();
    if (err || !p) die("the FMU's library does not export %s: %s", name, err ? err : "null symbol");
    return p;
}

/* ISO C has no conversion from void * to a function pointer; POSIX guarantees this copy works. */
#define LOAD(f, name) do { void *sym_ = symbol(f->lib, "fmi2" #name); memcpy(&f->name, &sym_, sizeof sym_); } while (0)

static void load(Fmi2 *f, const char *unzipdir, const char *model_identifier) {
    char path[PATH_MAX];
    if ((size_t)snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", unzipdir, model_identifier) >= sizeof path)
        die("path too long");
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) die("dlopen(%s): %s", path, dlerror());
    LOAD(f, GetTypesPlatform);
    LOAD(f, GetVersion);
    LOAD(f, Instantiate);
    LOAD(f, FreeInstance);
    LOAD(f, SetupExperiment);
    LOAD(f, EnterInitializationMode);
    LOAD(f, ExitInitializationMode);
    LOAD(f, Terminate);
    LOAD(f, SetReal);
    LOAD(f, SetInteger);
    LOAD(f, SetBoolean);
    LOAD(f, SetString);
    LOAD(f, GetReal);
    LOAD(f, GetInteger);
    LOAD(f, DoStep);
}

/* ------------------------------------------------------------------------------------------------------ */
/* Callbacks and the run. */

static const char *status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "OK";
    case fmi2Warning: return "Warning";
    case fmi2Discard: return "Discard";
    case fmi2Error: return "Error";
    case fmi2Fatal: return "Fatal";
    case fmi2Pending: return "Pending";
    }
    return "(not an fmi2Status)";
}

/* What the FMU must hand back as componentEnvironment. */
typedef struct {
    const char *instance_name;
    int bad_environment; /* the logger was called with another environment or instance name */
} Environment;

static Environment ENV = {"c-host", 0};

static void logger(fmi2ComponentEnvironment env, fmi2String instance_name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    if (env != &ENV || !instance_name || strcmp(instance_name, ENV.instance_name) != 0) ENV.bad_environment = 1;
    fprintf(stderr, "[%s] %s %s: ", status_name(status), instance_name ? instance_name : "(null)",
            category ? category : "(null)");
    va_list ap;
    va_start(ap, message);
    vfprintf(stderr, message, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* Checks the status of one FMI call: OK and Warning go on; anything else names the call and fails. */
typedef struct {
    Fmi2 *fmi;
    fmi2Component c;
} Run;

static void check(Run *run, fmi2Status s, const char *call, const char *detail) {
    if (s == fmi2OK || s == fmi2Warning) return;
    fprintf(stderr, "host: %s%s%s%s returned fmi2%s\n", call, detail ? "(" : "", detail ? detail : "", detail ? ")" : "",
            status_name(s));
    /* After fmi2Fatal no function may be called any more, not even fmi2FreeInstance. */
    if (s != fmi2Fatal && run->c) run->fmi->FreeInstance(run->c);
    exit(EXIT_FMI);
}

/* The file:// URI of a directory, percent-encoded (RFC 3986 unreserved characters and '/' kept). */
static char *file_uri(const char *dir) {
    char abs[PATH_MAX];
    if (!realpath(dir, abs)) die("resources directory %s: %s", dir, strerror(errno));
    char *uri = xmalloc(strlen(abs) * 3 + 16), *o = uri;
    o += sprintf(o, "file://");
    for (const unsigned char *p = (const unsigned char *)abs; *p; p++) {
        if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || strchr("-._~/", *p))
            *o++ = (char)*p;
        else
            o += sprintf(o, "%%%02X", *p);
    }
    *o = '\0';
    return uri;
}

/* A start value from the command line, parsed by the type of its variable before the FMU is loaded. */
typedef struct {
    const Variable *var;
    fmi2Real real;
    fmi2Integer integer;
    fmi2Boolean boolean;
    const char *string;
} StartValue;

static StartValue parse_start_value(const ModelDescription *md, const char *arg) {
    const char *eq = strchr(arg, '=');
    if (!eq) die("--set %s: expected NAME=VALUE", arg);
    char *name = xmalloc((size_t)(eq - arg) + 1);
    memcpy(name, arg, (size_t)(eq - arg));
    name[eq - arg] = '\0';
    StartValue sv = {find_variable(md, name), 0.0, 0, fmi2False, eq + 1};
    free(name);
    const char *text = eq + 1, *vname = sv.var->name;
    switch (sv.var->type) {
    case T_REAL:
        sv.real = parse_double(text, vname);
        break;
    case T_INTEGER:
    case T_ENUMERATION: {
        char *end;
        errno = 0;
        long x = strtol(text, &end, 10);
        if (end == text || *end || errno || x < INT_MIN || x > INT_MAX) die("%s: %s is not an Integer", vname, text);
        sv.integer = (fmi2Integer)x;
        break;
    }
    case T_BOOLEAN:
        if (strcmp(text, "true") == 0 || strcmp(text, "1") == 0) sv.boolean = fmi2True;
        else if (strcmp(text, "false") == 0 || strcmp(text, "0") == 0) sv.boolean = fmi2False;
        else die("%s: %s is not a Boolean (true, false, 1, 0)", vname, text);
        break;
    case T_STRING:
        break;
    default:
        die("%s: unknown type", vname);
    }
    return sv;
}

static void set_start_value(Run *run, const StartValue *sv) {
    const fmi2ValueReference *vr = &sv->var->vr;
    const char *name = sv->var->name;
    switch (sv->var->type) {
    case T_REAL: check(run, run->fmi->SetReal(run->c, vr, 1, &sv->real), "fmi2SetReal", name); break;
    case T_INTEGER:
    case T_ENUMERATION: check(run, run->fmi->SetInteger(run->c, vr, 1, &sv->integer), "fmi2SetInteger", name); break;
    case T_BOOLEAN: check(run, run->fmi->SetBoolean(run->c, vr, 1, &sv->boolean), "fmi2SetBoolean", name); break;
    default: check(run, run->fmi->SetString(run->c, vr, 1, &sv->string), "fmi2SetString", name); break;
    }
}

/* fmpy's isclose (math.isclose with its default rel_tol = 1e-9, abs_tol = 0). */
static int isclose(double a, double b) { return a == b || fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b)); }

typedef struct {
    const Variable **vars;
    size_t n;
    fmi2ValueReference *real_vr, *int_vr;
    size_t n_real, n_int;
    fmi2Real *reals;
    fmi2Integer *ints;
} Outputs;

static void record(Run *run, FILE *out, const Outputs *o, double time) {
    if (o->n_real) check(run, run->fmi->GetReal(run->c, o->real_vr, o->n_real, o->reals), "fmi2GetReal", NULL);
    if (o->n_int) check(run, run->fmi->GetInteger(run->c, o->int_vr, o->n_int, o->ints), "fmi2GetInteger", NULL);
    fprintf(out, "%.17g", time);
    size_t r = 0, i = 0;
    for (size_t k = 0; k < o->n; k++) {
        if (o->vars[k]->type == T_REAL) fprintf(out, ",%.17g", o->reals[r++]);
        else fprintf(out, ",%d", o->ints[i++]);
    }
    fputc('\n', out);
}

static void usage(void) {
    die("usage: host [--stop T] [--step H] [--out FILE] [--output NAME]... [--set NAME=VALUE]... [--guid GUID] "
        "[--list-variables] UNZIPDIR");
}

int main(int argc, char **argv) {
    const char *unzipdir = NULL, *out_path = NULL, *stop_arg = NULL, *step_arg = NULL, *guid_arg = NULL;
    const char **outputs = xmalloc((size_t)argc * sizeof *outputs), **sets = xmalloc((size_t)argc * sizeof *sets);
    size_t n_outputs = 0, n_sets = 0;
    int list = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char **value = NULL;
        if (strcmp(a, "--stop") == 0) value = &stop_arg;
        else if (strcmp(a, "--step") == 0) value = &step_arg;
        else if (strcmp(a, "--out") == 0) value = &out_path;
        else if (strcmp(a, "--guid") == 0) value = &guid_arg;
        else if (strcmp(a, "--output") == 0) value = &outputs[n_outputs++];
        else if (strcmp(a, "--set") == 0) value = &sets[n_sets++];
        else if (strcmp(a, "--list-variables") == 0) list = 1;
        else if (a[0] == '-' || unzipdir) usage();
        else unzipdir = a;
        if (value) {
            if (++i >= argc) usage();
            *value = argv[i];
        }
    }
    if (!unzipdir) usage();

    ModelDescription md;
    read_model_description(unzipdir, &md);
    if (list) {
        printf("guid\t%s\n", md.guid);
        for (size_t i = 0; i < md.n_vars; i++)
            printf("%s\t%u\t%s\n", md.vars[i].name, md.vars[i].vr, TYPE_NAMES[md.vars[i].type]);
        return 0;
    }

    static const char *const DEFAULT_OUTPUTS[] = {"tip.x1", "root.F1", "rotor.speed", "frame1.omega1"};
    if (n_outputs == 0)
        for (size_t k = 0; k < sizeof DEFAULT_OUTPUTS / sizeof DEFAULT_OUTPUTS[0]; k++) outputs[n_outputs++] = DEFAULT_OUTPUTS[k];
    Outputs o = {0};
    o.n = n_outputs;
    o.vars = xmalloc(n_outputs * sizeof *o.vars);
    o.real_vr = xmalloc(n_outputs * sizeof *o.real_vr);
    o.int_vr = xmalloc(n_outputs * sizeof *o.int_vr);
    o.reals = xmalloc(n_outputs * sizeof *o.reals);
    o.ints = xmalloc(n_outputs * sizeof *o.ints);
    for (size_t k = 0; k < n_outputs; k++) {
        const Variable *v = o.vars[k] = find_variable(&md, outputs[k]);
        if (v->type == T_REAL) o.real_vr[o.n_real++] = v->vr;
        else if (v->type == T_INTEGER || v->type == T_ENUMERATION) o.int_vr[o.n_int++] = v->vr;
        else die("output %s is a %s; this host records Real and Integer variables", v->name, TYPE_NAMES[v->type]);
    }
    /* Every start value is looked up and parsed before anything is loaded: a typo is a usage error. */
    StartValue *start_values = xmalloc((n_sets + 1) * sizeof *start_values);
    for (size_t k = 0; k < n_sets; k++) start_values[k] = parse_start_value(&md, sets[k]);

    double start = md.has_start ? md.start : 0.0;
    if (!stop_arg && !md.has_stop) die("no --stop and no DefaultExperiment stopTime");
    if (!step_arg && !md.has_step) die("no --step and no DefaultExperiment stepSize");
    double stop = stop_arg ? parse_double(stop_arg, "--stop") : md.stop;
    double step = step_arg ? parse_double(step_arg, "--step") : md.step;
    if (!(step > 0.0)) die("--step must be positive");
    if (!(stop > start)) die("the stop time must be after the start time %g", start);

    FILE *out = stdout;
    if (out_path && !(out = fopen(out_path, "w"))) die("cannot write %s: %s", out_path, strerror(errno));

    Fmi2 fmi;
    load(&fmi, unzipdir, md.model_identifier);
    if (strcmp(fmi.GetVersion(), fmi2Version) != 0) die("fmi2GetVersion returned %s, expected %s", fmi.GetVersion(), fmi2Version);
    if (strcmp(fmi.GetTypesPlatform(), fmi2TypesPlatform) != 0)
        die("fmi2GetTypesPlatform returned %s, expected %s", fmi.GetTypesPlatform(), fmi2TypesPlatform);

    char resources[PATH_MAX];
    if ((size_t)snprintf(resources, sizeof resources, "%s/resources", unzipdir) >= sizeof resources) die("path too long");
    char *resource_uri = file_uri(resources);

    /* The FMU may keep this pointer for the instance's lifetime: static storage. */
    static fmi2CallbackFunctions callbacks;
    callbacks.logger = logger;
    callbacks.allocateMemory = calloc;
    callbacks.freeMemory = free;
    callbacks.stepFinished = NULL;
    callbacks.componentEnvironment = &ENV;

    Run run = {&fmi, NULL};
    const char *guid = guid_arg ? guid_arg : md.guid;
    run.c = fmi.Instantiate(ENV.instance_name, fmi2CoSimulation, guid, resource_uri, &callbacks, fmi2False, fmi2False);
    if (!run.c) {
        fprintf(stderr, "host: fmi2Instantiate(guid %s) returned NULL\n", guid);
        return EXIT_FMI;
    }

    check(&run, fmi.SetupExperiment(run.c, fmi2False, 0.0, start, fmi2True, stop), "fmi2SetupExperiment", NULL);
    for (size_t k = 0; k < n_sets; k++) set_start_value(&run, &start_values[k]);
    check(&run, fmi.EnterInitializationMode(run.c), "fmi2EnterInitializationMode", NULL);
    check(&run, fmi.ExitInitializationMode(run.c), "fmi2ExitInitializationMode", NULL);

    fprintf(out, "time");
    for (size_t k = 0; k < o.n; k++) fprintf(out, ",%s", o.vars[k]->name);
    fputc('\n', out);
    double time = start;
    record(&run, out, &o, time);
    /* fmpy's simulateCS loop: communication points start + n h, the last one moved onto the stop time. */
    for (unsigned long n = 1; !(time > stop || isclose(time, stop)); n++) {
        double next = start + (double)n * step;
        if (next > stop && !isclose(next, stop)) next = stop;
        char detail[96];
        snprintf(detail, sizeof detail, "t = %.17g, h = %.17g", time, next - time);
        check(&run, fmi.DoStep(run.c, time, next - time, fmi2True), "fmi2DoStep", detail);
        time = next;
        record(&run, out, &o, time);
    }
    check(&run, fmi.Terminate(run.c), "fmi2Terminate", NULL);
    fmi.FreeInstance(run.c);
    if (dlclose(fmi.lib) != 0) die("dlclose: %s", dlerror());
    if (out != stdout && fclose(out) != 0) die("cannot write %s", out_path);
    if (ENV.bad_environment) {
        fprintf(stderr, "host: the FMU called the logger with another componentEnvironment or instance name\n");
        return EXIT_FMI;
    }
    return 0;
}
