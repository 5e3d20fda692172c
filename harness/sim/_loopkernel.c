/* The loop's fused update for the JSBSim backend and the paper's law, compiled (optional).
 *
 * harness/sim/loop_kernel.py builds a Kernel from the backend's bound node getters and
 * setters, the law's gains and state, the divergence rules' bounds and the log's buffer;
 * Kernel.update(k, t_s, north_m, east_m, alt_m, course_rad, speed_mps, course_rate_radps,
 * vertical_speed_mps, truth) is harness.sim.pipeline's fused update and
 * aapf_pid.NonlinearPID.step in one C call: the same IEEE operations in the same order
 * (built with -ffp-contract=off, no -march, no fast-math), every rare path (a divergence, a
 * refused input, a gust being stepped, a flight-model error) handed to the Python callables
 * the pipeline gives. The law is _loopkernel_law.h's. tests/test_loop_kernel.py holds it to
 * the pure-Python path bit for bit. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

#include "_loopkernel_law.h"

#define N_GET 21 /* the backend's loop_values getters */
#define N_ST 25  /* AircraftState's fields */
#define WIDTH (N_ST + 6 + 4 + 3 + N_TERMS)

typedef struct {
    PyObject_HEAD
    PyObject *getters[N_GET];
    PyObject *set_heading, *set_pitch, *set_airspeed, *run;
    PyObject *check, *diverged, *on_lost, *on_error;
    PyObject *wind, *advance, *buf;
    double lat0, mlat, lon0, mlon, ft, nan, deg_per_rad;
    Law law;
    double min_agl, max_error, stall, last_sub_s, pitch_offset, two_pi, dt_c;
    Py_ssize_t steps, last;
    double gust[3];
    double st[N_ST], e3, known[3];
    int have_state;
} Kernel;

static PyObject *s_steady, *s_slow;

/* Python's float % (floatobject.c's float_rem): the result takes the divisor's sign. */
static double py_mod(double v, double w) {
    double m = fmod(v, w);
    if (m) {
        if ((w < 0) != (m < 0)) m += w;
    } else {
        m = copysign(0.0, w);
    }
    return m;
}

/* An error leaving update: the law's state synced first (the error kept). */
static PyObject *fail(Kernel *self) {
    PyObject *type, *value, *tb;
    PyErr_Fetch(&type, &value, &tb);
    if (law_sync(&self->law) < 0) PyErr_Clear();
    PyErr_Restore(type, value, tb);
    return NULL;
}

static int write_row(Kernel *self, Py_ssize_t k, const double *row) {
    Py_buffer view;
    if (PyObject_GetBuffer(self->buf, &view, PyBUF_WRITABLE) < 0) return -1;
    Py_ssize_t at = k * (Py_ssize_t)(WIDTH * sizeof(double));
    if (k < 0 || at + (Py_ssize_t)(WIDTH * sizeof(double)) > view.len) {
        PyBuffer_Release(&view);
        PyErr_Format(PyExc_IndexError, "row %zd is outside the log", k);
        return -1;
    }
    memcpy((char *)view.buf + at, row, WIDTH * sizeof(double));
    PyBuffer_Release(&view);
    return 0;
}

/* A lost run's row (the setpoints and terms NaN), its divergence recorded; the cause back. */
static PyObject *lost(Kernel *self, Py_ssize_t k, double t, PyObject *cause, const double *err) {
    double row[WIDTH];
    int i;
    memcpy(row, self->st, sizeof self->st);
    memcpy(row + N_ST, err, 6 * sizeof(double));
    for (i = 0; i < 4; i++) row[N_ST + 6 + i] = self->nan;
    memcpy(row + N_ST + 10, self->gust, sizeof self->gust);
    for (i = 0; i < N_TERMS; i++) row[N_ST + 13 + i] = self->nan;
    if (write_row(self, k, row) < 0) return fail(self);
    PyObject *tf = PyFloat_FromDouble(t);
    if (tf == NULL) return fail(self);
    PyObject *args[2] = {tf, cause};
    PyObject *r = PyObject_Vectorcall(self->on_lost, args, 2, NULL);
    Py_DECREF(tf);
    if (r == NULL) return fail(self);
    Py_DECREF(r);
    if (law_sync(&self->law) < 0) return NULL;
    Py_INCREF(cause);
    return cause;
}

/* The backend's failure as the run's divergence: on_error(t, exc) gives the cause. */
static PyObject *flight_model_error(Kernel *self, double t) {
    if (!PyErr_ExceptionMatches(PyExc_Exception)) return fail(self);
    PyObject *type, *value, *tb;
    PyErr_Fetch(&type, &value, &tb);
    PyErr_NormalizeException(&type, &value, &tb);
    if (tb != NULL && value != NULL) PyException_SetTraceback(value, tb);
    PyObject *tf = PyFloat_FromDouble(t);
    PyObject *r = NULL;
    if (tf != NULL) {
        PyObject *args[2] = {tf, value ? value : Py_None};
        r = PyObject_Vectorcall(self->on_error, args, 2, NULL);
        Py_DECREF(tf);
    }
    Py_XDECREF(type);
    Py_XDECREF(value);
    Py_XDECREF(tb);
    if (r == NULL) return fail(self);
    if (law_sync(&self->law) < 0) {
        Py_DECREF(r);
        return NULL;
    }
    return r;
}

static int set3(Kernel *self, double heading, double pitch, double airspeed) {
    PyObject *setters[3] = {self->set_heading, self->set_pitch, self->set_airspeed};
    double v[3] = {heading * self->deg_per_rad, pitch * self->deg_per_rad, airspeed};
    for (int i = 0; i < 3; i++) {
        PyObject *f = PyFloat_FromDouble(v[i]);
        if (f == NULL) return -1;
        PyObject *r = PyObject_CallOneArg(setters[i], f);
        Py_DECREF(f);
        if (r == NULL) return -1;
        Py_DECREF(r);
    }
    return 0;
}

static int arg_double(PyObject *o, double *out) {
    if (PyFloat_CheckExact(o)) {
        *out = PyFloat_AS_DOUBLE(o);
        return 0;
    }
    double v = PyFloat_AsDouble(o);
    if (v == -1.0 && PyErr_Occurred()) return -1;
    *out = v;
    return 0;
}

/* The state read: loop_values's expressions (time and the body rates NaN, unread). */
static int read_state(Kernel *self) {
    double v[N_GET];
    for (int i = 0; i < N_GET; i++) {
        if (call_double(self->getters[i], NULL, 0, &v[i]) < 0) return -1;
    }
    double ft = self->ft, *st = self->st;
    st[0] = self->nan;
    st[1] = (v[0] - self->lat0) * self->mlat;
    st[2] = (v[1] - self->lon0) * self->mlon;
    for (int i = 2; i < 9; i++) st[i + 1] = v[i] * ft;     /* alt, agl, vn, ve, vd, vt, vg */
    for (int i = 9; i < 14; i++) st[i + 1] = v[i];         /* phi, theta, psi, alpha, beta */
    st[15] = st[16] = st[17] = self->nan;                  /* p, q, r */
    for (int i = 14; i < 18; i++) st[i + 4] = v[i];        /* throttle, aileron, elevator, rudder */
    for (int i = 18; i < 21; i++) st[i + 4] = v[i] * ft;   /* the total wind */
    self->have_state = 1;
    return 0;
}

static PyObject *Kernel_update(Kernel *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 10) {
        PyErr_Format(PyExc_TypeError, "update takes 10 arguments (%zd given)", nargs);
        return NULL;
    }
    Py_ssize_t k = PyLong_AsSsize_t(args[0]);
    if (k == -1 && PyErr_Occurred()) return NULL;
    double a[8];
    for (int i = 0; i < 8; i++)
        if (arg_double(args[i + 1], &a[i]) < 0) return NULL;
    double t = a[0], pn = a[1], pe = a[2], pa = a[3], course = a[4], speed = a[5], rate = a[6], vz = a[7];
    PyObject *truth = args[9];
    if (read_state(self) < 0) return fail(self);
    const double *st = self->st;
    double north = st[1], east = st[2], alt = st[3], agl = st[4], vn = st[5], ve = st[6], vd = st[7];
    double airspeed = st[8], roll = st[10], pitch = st[11], heading = st[12];
    double c, s;
    if (k_cos_sin(&self->law, course, &c, &s) < 0) return fail(self);
    double dn = pn - north, de_ = pe - east;
    double ex = c * dn + s * de_, ey = -s * dn + c * de_, ez = pa - alt;
    double dvn = speed * c - vn, dve = speed * s - ve;
    double rx = c * dvn + s * dve + rate * ey, ry = -s * dvn + c * dve - rate * ex, rz = vz + vd;
    double err[6];
    if (truth == Py_None) {
        err[0] = ex, err[1] = ey, err[2] = ez, err[3] = rx, err[4] = ry, err[5] = rz;
    } else {
        if (!PyTuple_Check(truth) || PyTuple_GET_SIZE(truth) != 8) {
            PyErr_SetString(PyExc_ValueError, "truth must be a tuple of 8 floats or None");
            return fail(self);
        }
        double tr[8];
        for (int i = 0; i < 8; i++)
            if (arg_double(PyTuple_GET_ITEM(truth, i), &tr[i]) < 0) return fail(self);
        double tc, ts;
        if (k_cos_sin(&self->law, tr[3], &tc, &ts) < 0) return fail(self);
        dn = tr[0] - north, de_ = tr[1] - east;
        double tx = tc * dn + ts * de_, ty = -ts * dn + tc * de_;
        err[0] = tx, err[1] = ty, err[2] = tr[2] - alt;
        dvn = tr[5] - vn, dve = tr[6] - ve;
        err[3] = tc * dvn + ts * dve + tr[4] * ty;
        err[4] = -ts * dvn + tc * dve - tr[4] * tx;
        err[5] = tr[7] + vd;
        self->known[0] = ex, self->known[1] = ey, self->known[2] = ez;
    }
    double e3 = self->e3 = sqrt(err[0] * err[0] + err[1] * err[1] + err[2] * err[2]);
    int plain = isfinite(north + east + alt + airspeed + roll + pitch + heading) && agl >= self->min_agl
                && e3 <= self->max_error && airspeed >= self->stall;
    if (plain) {
        PyObject *slow = PyObject_GetAttr(self->check, s_slow);
        if (slow == NULL) return fail(self);
        plain = slow == Py_None;
        Py_DECREF(slow);
    }
    if (!plain) {
        double d[10] = {t, north, east, alt, agl, airspeed, roll, pitch, heading, e3};
        PyObject *dargs[10];
        int i;
        for (i = 0; i < 10; i++) {
            dargs[i] = PyFloat_FromDouble(d[i]);
            if (dargs[i] == NULL) break;
        }
        PyObject *cause = i == 10 ? PyObject_Vectorcall(self->diverged, dargs, 10, NULL) : NULL;
        while (i--) Py_DECREF(dargs[i]);
        if (cause == NULL) return fail(self);
        if (cause != Py_None) {
            PyObject *r = lost(self, k, t, cause, err);
            Py_DECREF(cause);
            return r;
        }
        Py_DECREF(cause);
    }
    double in[9] = {ex, ey, ez, rx, ry, rz, speed, rate, self->dt_c}, row[WIDTH];
    double *terms = row + N_ST + 13;
    if (law_step(&self->law, in, terms) < 0) return fail(self);
    double offset = terms[3], heading_sp = py_mod(course + offset, self->two_pi);
    double pitch_sp = terms[4] + self->pitch_offset, airspeed_sp = terms[5];
    if (!isfinite(heading_sp + pitch_sp + airspeed_sp)
        && !(isfinite(heading_sp) && isfinite(pitch_sp) && isfinite(airspeed_sp))) {
        PyObject *cause = PyUnicode_FromString("non-finite setpoint from the controller");
        if (cause == NULL) return fail(self);
        PyObject *r = lost(self, k, t, cause, err);
        Py_DECREF(cause);
        return r;
    }
    memcpy(row, st, sizeof self->st);
    memcpy(row + N_ST, err, sizeof err);
    row[N_ST + 6] = heading_sp, row[N_ST + 7] = pitch_sp, row[N_ST + 8] = airspeed_sp, row[N_ST + 9] = offset;
    memcpy(row + N_ST + 10, self->gust, sizeof self->gust);
    if (write_row(self, k, row) < 0) return fail(self);
    if (k == self->last) {
        if (set3(self, heading_sp, pitch_sp, airspeed_sp) < 0) return flight_model_error(self, t);
        if (law_sync(&self->law) < 0) return NULL;
        Py_RETURN_NONE;
    }
    PyObject *until = PyObject_GetAttr(self->wind, s_steady);
    if (until == NULL) return flight_model_error(self, t);
    double until_s;
    int bad = arg_double(until, &until_s);
    Py_DECREF(until);
    if (bad < 0) return flight_model_error(self, t);
    if (set3(self, heading_sp, pitch_sp, airspeed_sp) < 0) return flight_model_error(self, t);
    if (t + self->last_sub_s + 1e-12 < until_s) {
        for (Py_ssize_t j = 0; j < self->steps; j++) {
            PyObject *r = PyObject_CallNoArgs(self->run);
            if (r == NULL) return flight_model_error(self, t);
            Py_DECREF(r);
        }
        Py_RETURN_NONE;
    }
    PyObject *pos = Py_BuildValue("(ddd)", north, east, -alt);
    PyObject *tf = PyFloat_FromDouble(t), *af = PyFloat_FromDouble(airspeed);
    PyObject *g = NULL;
    if (pos != NULL && tf != NULL && af != NULL) {
        PyObject *gargs[3] = {tf, af, pos};
        g = PyObject_Vectorcall(self->advance, gargs, 3, NULL);
    }
    Py_XDECREF(pos);
    Py_XDECREF(tf);
    Py_XDECREF(af);
    if (g == NULL) return flight_model_error(self, t);
    PyObject *seq = PySequence_Fast(g, "the stepper's gust must be a sequence");
    Py_DECREF(g);
    if (seq == NULL || PySequence_Fast_GET_SIZE(seq) != 3) {
        if (seq != NULL) {
            Py_DECREF(seq);
            PyErr_SetString(PyExc_ValueError, "the stepper's gust must hold 3 values");
        }
        return flight_model_error(self, t);
    }
    double gv[3];
    for (int i = 0; i < 3; i++) {
        if (arg_double(PySequence_Fast_GET_ITEM(seq, i), &gv[i]) < 0) {
            Py_DECREF(seq);
            return flight_model_error(self, t);
        }
    }
    Py_DECREF(seq);
    memcpy(self->gust, gv, sizeof gv);
    Py_RETURN_NONE;
}

static PyObject *tuple_of(const double *v, int n) {
    PyObject *t = PyTuple_New(n);
    if (t == NULL) return NULL;
    for (int i = 0; i < n; i++) {
        PyObject *f = PyFloat_FromDouble(v[i]);
        if (f == NULL) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, f);
    }
    return t;
}

static PyObject *Kernel_state(Kernel *self, PyObject *unused) {
    return self->have_state ? tuple_of(self->st, N_ST) : PyTuple_New(0);
}

static PyObject *Kernel_known_error(Kernel *self, PyObject *unused) { return tuple_of(self->known, 3); }

static PyObject *Kernel_error_3d_m(Kernel *self, PyObject *unused) { return PyFloat_FromDouble(self->e3); }

static PyObject *Kernel_sync(Kernel *self, PyObject *unused) {
    if (law_sync(&self->law) < 0) return NULL;
    Py_RETURN_NONE;
}

static int get_doubles(PyObject *seq, double *out, Py_ssize_t n, const char *what) {
    PyObject *f = PySequence_Fast(seq, what);
    if (f == NULL) return -1;
    if (PySequence_Fast_GET_SIZE(f) != n) {
        Py_DECREF(f);
        PyErr_Format(PyExc_ValueError, "%s: %zd values expected", what, n);
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        if (arg_double(PySequence_Fast_GET_ITEM(f, i), &out[i]) < 0) {
            Py_DECREF(f);
            return -1;
        }
    }
    Py_DECREF(f);
    return 0;
}

static int Kernel_init(Kernel *self, PyObject *args, PyObject *kw) {
    PyObject *getters, *setters, *consts, *gains, *acc, *funcs, *callbacks;
    int printed;
    Py_ssize_t steps, last;
    if (!PyArg_ParseTuple(args, "OOOpOOOOnn", &getters, &setters, &consts, &printed, &gains, &acc, &funcs,
                          &callbacks, &steps, &last))
        return -1;
    if (self->run != NULL) {
        PyErr_SetString(PyExc_TypeError, "a Kernel is initialised once");
        return -1;
    }
    PyObject *g = PySequence_Fast(getters, "getters");
    if (g == NULL) return -1;
    if (PySequence_Fast_GET_SIZE(g) != N_GET) {
        Py_DECREF(g);
        PyErr_Format(PyExc_ValueError, "getters: %d callables expected", N_GET);
        return -1;
    }
    for (int i = 0; i < N_GET; i++) {
        Py_XSETREF(self->getters[i], Py_NewRef(PySequence_Fast_GET_ITEM(g, i)));
    }
    Py_DECREF(g);
    if (!PyArg_ParseTuple(setters, "OOOO", &self->set_heading, &self->set_pitch, &self->set_airspeed, &self->run))
        return -1;
    Py_INCREF(self->set_heading);
    Py_INCREF(self->set_pitch);
    Py_INCREF(self->set_airspeed);
    Py_INCREF(self->run);
    Law *law = &self->law;
    if (!PyArg_ParseTuple(funcs, "OOOOO", &law->pid, &law->step, &law->hypot, &law->atan2, &law->cos)) return -1;
    Py_INCREF(law->pid);
    Py_INCREF(law->step);
    Py_INCREF(law->hypot);
    Py_INCREF(law->atan2);
    Py_INCREF(law->cos);
    if (!PyArg_ParseTuple(callbacks, "OOOOOOO", &self->check, &self->diverged, &self->on_lost, &self->on_error,
                          &self->wind, &self->advance, &self->buf))
        return -1;
    Py_INCREF(self->check);
    Py_INCREF(self->diverged);
    Py_INCREF(self->on_lost);
    Py_INCREF(self->on_error);
    Py_INCREF(self->wind);
    Py_INCREF(self->advance);
    Py_INCREF(self->buf);
    double c[14];
    if (get_doubles(consts, c, 14, "consts") < 0 || get_doubles(gains, law->k, 12, "gains") < 0
        || get_doubles(acc, law->acc, 3, "accumulators") < 0)
        return -1;
    self->lat0 = c[0], self->mlat = c[1], self->lon0 = c[2], self->mlon = c[3], self->ft = c[4];
    self->nan = c[5], self->deg_per_rad = c[6], self->min_agl = c[7], self->max_error = c[8];
    self->stall = c[9], self->last_sub_s = c[10], self->pitch_offset = c[11], self->two_pi = c[12];
    self->dt_c = c[13];
    law->printed = printed;
    self->steps = steps, self->last = last;
    self->gust[0] = self->gust[1] = self->gust[2] = 0.0;
    self->e3 = self->known[0] = self->known[1] = self->known[2] = self->nan;
    self->have_state = 0;
    law->stepped = 0;
    return 0;
}

/* every object a Kernel holds, for the collector */
#define KERNEL_OBJECTS(X)                                                                              \
    X(set_heading) X(set_pitch) X(set_airspeed) X(run) X(law.pid) X(law.step) X(law.hypot) X(law.atan2)   \
    X(law.cos) X(check) X(diverged) X(on_lost) X(on_error) X(wind) X(advance) X(buf)

static int Kernel_traverse(Kernel *self, visitproc visit, void *arg) {
    for (int i = 0; i < N_GET; i++) Py_VISIT(self->getters[i]);
#define VISIT(name) Py_VISIT(self->name);
    KERNEL_OBJECTS(VISIT)
#undef VISIT
    return 0;
}

static int Kernel_clear(Kernel *self) {
    for (int i = 0; i < N_GET; i++) Py_CLEAR(self->getters[i]);
#define CLEAR(name) Py_CLEAR(self->name);
    KERNEL_OBJECTS(CLEAR)
#undef CLEAR
    return 0;
}

static void Kernel_dealloc(Kernel *self) {
    PyObject_GC_UnTrack(self);
    Kernel_clear(self);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static PyMethodDef Kernel_methods[] = {
    {"update", (PyCFunction)(void (*)(void))Kernel_update, METH_FASTCALL,
     "update(k, t_s, north_m, east_m, alt_m, course_rad, speed_mps, course_rate_radps, vertical_speed_mps, "
     "truth) -> None or the divergence's cause (harness.sim.pipeline's fused update)"},
    {"state", (PyCFunction)Kernel_state, METH_NOARGS, "the state read at the last update (a tuple)"},
    {"known_error", (PyCFunction)Kernel_known_error, METH_NOARGS, "the known error of the last update with a truth"},
    {"error_3d_m", (PyCFunction)Kernel_error_3d_m, METH_NOARGS, "the logged 3-D error at the last update [m]"},
    {"sync", (PyCFunction)Kernel_sync, METH_NOARGS, "write the law's state back into its NonlinearPID"},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject KernelType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "harness.sim._loopkernel.Kernel",
    .tp_basicsize = sizeof(Kernel),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_GC,
    .tp_doc = "The fused update of harness.sim.pipeline with the paper's law, compiled.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Kernel_init,
    .tp_dealloc = (destructor)Kernel_dealloc,
    .tp_traverse = (traverseproc)Kernel_traverse,
    .tp_clear = (inquiry)Kernel_clear,
    .tp_methods = Kernel_methods,
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_loopkernel",
                                    "The loop's fused update, compiled (harness/sim/loop_kernel.py).", -1, NULL};

PyMODINIT_FUNC PyInit__loopkernel(void) {
    if (PyType_Ready(&KernelType) < 0) return NULL;
    s_steady = PyUnicode_InternFromString("steady_until_s");
    s_slow = PyUnicode_InternFromString("slow_since_s");
    if (!s_steady || !s_slow || law_names() < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    if (PyModule_AddIntConstant(m, "WIDTH", WIDTH) < 0 || PyModule_AddObjectRef(m, "Kernel", (PyObject *)&KernelType) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
