/* aapf_pid.NonlinearPID.step in C, for the loop's kernel (harness/sim/_loopkernel.c).
 *
 * The same checks and the same IEEE operations in the same order as the Python step; the
 * constants and the state are the NonlinearPID's own (its _k, _printed, _acc_x/y/z, _prev),
 * read when the kernel is built and written back by law_sync. math.hypot is called, not
 * reimplemented (CPython's algorithm is not libm's); atan2 is libm's where CPython's m_atan2
 * calls it and math.atan2 otherwise; cos and sin libm's for a finite angle. A refused input
 * goes to the Python step, which raises its own message. */
#ifndef AAPF_LOOPKERNEL_LAW_H
#define AAPF_LOOPKERNEL_LAW_H

#include <Python.h>
#include <math.h>
#include <string.h>

#define N_TERMS 34 /* aapf_pid.TERM_NAMES */

typedef struct {
    PyObject *pid, *step, *hypot, *atan2, *cos; /* the NonlinearPID, its step, math's functions */
    double k[12];                               /* step's gains, in NonlinearPID._k's order */
    int printed;
    double acc[3], prev[3];
    int stepped; /* the law has run at least once: prev is set */
} Law;

static PyObject *s_acc_x, *s_acc_y, *s_acc_z, *s_prev;

static int law_names(void) {
    s_acc_x = PyUnicode_InternFromString("_acc_x");
    s_acc_y = PyUnicode_InternFromString("_acc_y");
    s_acc_z = PyUnicode_InternFromString("_acc_z");
    s_prev = PyUnicode_InternFromString("_prev");
    return (s_acc_x && s_acc_y && s_acc_z && s_prev) ? 0 : -1;
}

/* f(args...) -> double through a Python callable; -1 with an error set on failure. */
static int call_double(PyObject *f, PyObject *const *args, size_t n, double *out) {
    PyObject *r = PyObject_Vectorcall(f, args, n, NULL);
    if (r == NULL) return -1;
    double v = PyFloat_CheckExact(r) ? PyFloat_AS_DOUBLE(r) : PyFloat_AsDouble(r);
    Py_DECREF(r);
    if (v == -1.0 && PyErr_Occurred()) return -1;
    *out = v;
    return 0;
}

static int call_floats(PyObject *f, const double *x, size_t n, double *out) {
    PyObject *args[3];
    size_t i;
    for (i = 0; i < n; i++) {
        args[i] = PyFloat_FromDouble(x[i]);
        if (args[i] == NULL) {
            while (i--) Py_DECREF(args[i]);
            return -1;
        }
    }
    int rc = call_double(f, args, n, out);
    for (i = 0; i < n; i++) Py_DECREF(args[i]);
    return rc;
}

static int k_hypot(Law *self, const double *x, size_t n, double *out) {
    return call_floats(self->hypot, x, n, out);
}

/* math.atan2(y, x): libm's where CPython's m_atan2 would call it, math.atan2 elsewhere. */
static int k_atan2(Law *self, double y, double x, double *out) {
    if (isfinite(x) && isfinite(y) && y != 0.0) {
        *out = atan2(y, x);
        return 0;
    }
    double a[2] = {y, x};
    return call_floats(self->atan2, a, 2, out);
}

/* math.cos and math.sin of one angle: libm's for a finite angle (what math_1 returns),
 * else math.cos's answer or its error. */
static int k_cos_sin(Law *self, double a, double *c, double *s) {
    if (isfinite(a)) {
        *c = cos(a);
        *s = sin(a);
        return 0;
    }
    if (call_floats(self->cos, &a, 1, c) < 0) return -1; /* inf: ValueError, as math.cos */
    *s = sin(a);                                         /* NaN in, NaN out: as math.sin */
    return 0;
}

static int set_attr_double(PyObject *o, PyObject *name, double v) {
    PyObject *f = PyFloat_FromDouble(v);
    if (f == NULL) return -1;
    int rc = PyObject_SetAttr(o, name, f);
    Py_DECREF(f);
    return rc;
}

/* The law's state back into the NonlinearPID (its accumulators and last error). */
static int law_sync(Law *self) {
    if (set_attr_double(self->pid, s_acc_x, self->acc[0]) < 0 || set_attr_double(self->pid, s_acc_y, self->acc[1]) < 0
        || set_attr_double(self->pid, s_acc_z, self->acc[2]) < 0)
        return -1;
    if (!self->stepped) return 0;
    PyObject *prev = Py_BuildValue("(ddd)", self->prev[0], self->prev[1], self->prev[2]);
    if (prev == NULL) return -1;
    int rc = PyObject_SetAttr(self->pid, s_prev, prev);
    Py_DECREF(prev);
    return rc;
}

/* The law's exceptional path: its own state synced, the Python step refuses the inputs. */
static int refuse(Law *self, const double *in) {
    if (law_sync(self) < 0) return -1;
    double d[9];
    memcpy(d, in, sizeof d);
    PyObject *args[9];
    int i;
    for (i = 0; i < 9; i++) {
        args[i] = PyFloat_FromDouble(d[i]);
        if (args[i] == NULL) break;
    }
    PyObject *r = i == 9 ? PyObject_Vectorcall(self->step, args, 9, NULL) : NULL;
    while (i--) Py_DECREF(args[i]);
    if (r != NULL) {
        Py_DECREF(r);
        PyErr_SetString(PyExc_SystemError, "the loop kernel's law accepted what NonlinearPID.step refused");
    }
    return -1;
}

/* aapf_pid.NonlinearPID.step: the same checks, the same operations in the same order. */
static int law_step(Law *self, const double *in, double *out) {
    double ex = in[0], ey = in[1], ez = in[2], rx = in[3], ry = in[4], rz = in[5];
    double speed = in[6], rate = in[7], dt = in[8];
    if (!(0.0 < dt && dt < INFINITY) || !(0.0 <= speed && speed < INFINITY)
        || !isfinite(ex + ey + ez + rx + ry + rz + rate))
        return refuse(self, in);
    const double *g = self->k;
    double alpha = g[0], beta = g[1], gamma = g[2], eps = g[3], dix1 = g[4], dix2 = g[5], diy = g[6], diz = g[7];
    double ddx1 = g[8], ddx2 = g[9], ddy = g[10], ddz = g[11];
    double r = -ex;
    double acc_x = self->acc[0] + r * dt, acc_y = self->acc[1] + ey * dt, acc_z = self->acc[2] + ez * dt;
    /* step() changes its state here, before anything that can fail (an infinite turn angle) */
    self->prev[0] = ex;
    self->prev[1] = ey;
    self->prev[2] = ez;
    self->stepped = 1;
    self->acc[0] = acc_x;
    self->acc[1] = acc_y;
    self->acc[2] = acc_z;
    double i_x = ((acc_x >= 0.0) == (r >= 0.0)) ? acc_x : 0.0;
    double i_y = ((acc_y >= 0.0) == (ey >= 0.0)) ? acc_y : 0.0;
    double i_z = ((acc_z >= 0.0) == (ez >= 0.0)) ? acc_z : 0.0;
    double k_i = fabs(i_x);
    double n = self->printed ? alpha * speed : speed;
    double k_d, i_cx, d_cx, slope_raw, slope, p_x, pid_x, accel;
    if (r >= 0.0) {
        k_d = -rx;
        i_cx = dix1 * k_i;
        d_cx = ddx1 * k_d;
        slope_raw = alpha + i_cx + d_cx;
        slope = slope_raw > 0.0 ? slope_raw : 0.0;
        p_x = n / (1.0 + alpha * r * r);
        pid_x = n / (1.0 + slope * r * r);
        accel = 0.0;
    } else {
        k_d = rx;
        i_cx = dix2 * k_i;
        d_cx = ddx2 * k_d;
        slope_raw = beta + i_cx + d_cx;
        slope = slope_raw > 0.0 ? slope_raw : 0.0;
        p_x = n + beta * r * r;
        pid_x = n + slope * r * r;
        accel = 1.0;
    }
    double p_y = gamma * ey * fabs(ey), p_z = gamma * ez * fabs(ez);
    double i_cy = diy * i_y, i_cz = diz * i_z, d_cy = ddy * ry, d_cz = ddz * rz;
    double pid_y = p_y + i_cy + d_cy, pid_z = p_z + i_cz + d_cz;
    double angle = eps * rate, vx, vy;
    if (angle == 0.0) {
        vx = pid_x;
        vy = pid_y;
    } else {
        double c, s;
        if (k_cos_sin(self, angle, &c, &s) < 0) return -1;
        vx = pid_x * c - pid_y * s;
        vy = pid_x * s + pid_y * c;
    }
    double heading, pitch, airspeed, h2;
    if (k_atan2(self, vy, vx, &heading) < 0) return -1;
    if (heading == -Py_MATH_PI) heading = Py_MATH_PI; /* keep (-pi, pi] */
    double v2[2] = {vx, vy}, v3[3] = {vx, vy, pid_z};
    if (k_hypot(self, v2, 2, &h2) < 0 || k_atan2(self, pid_z, h2, &pitch) < 0 || k_hypot(self, v3, 3, &airspeed) < 0)
        return -1;
    double t[N_TERMS] = {vx, vy, pid_z, heading, pitch, airspeed, accel, p_x, p_y, p_z, acc_x, acc_y,
                         acc_z, i_x, i_y, i_z, k_i, rx, ry, rz, k_d, i_cx, i_cy, i_cz, d_cx, d_cy,
                         d_cz, slope_raw, slope, slope_raw < 0.0 ? 1.0 : 0.0, pid_x, pid_y, pid_z, angle};
    memcpy(out, t, sizeof t);
    return 0;
}

#endif
