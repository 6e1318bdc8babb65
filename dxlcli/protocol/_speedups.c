/* Optional C speed-up for dxlcli.protocol.parser (built as the top-level
 * module _dxlcli_speedups; dxlcli.protocol.accel loads it when present).
 *
 * One job: take_frames() consumes the run of clean packets that starts
 * exactly at a position of the parser's buffer (header, length and CRC good,
 * the whole packet present) and appends the same Frame objects the
 * pure-Python parser builds. It stops at the first byte that is anything
 * else (garbage, a bad header, a bad CRC, a packet not yet complete) and
 * returns that position: the Python parser handles every such case itself,
 * so there is one definition of what is reported and why.
 *
 * tests/protocol/test_speedups.py checks that the two paths give equal
 * events on random, damaged and hostile streams in random chunkings.
 *
 * SOURCE_HASH is baked in by setup.py (the hash of this file, see
 * dxlcli.protocol.accel.source_hash): a build from other sources is not used.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#ifndef SOURCE_HASH
#define SOURCE_HASH "unknown" /* built without setup.py: never trusted */
#endif

static PyObject *frame_type, *instruction_type, *status_type, *unstuff_func;
static PyObject *empty_args;
static PyObject *s_packet, *s_raw, *s_offset, *s_stuffed, *s_servo_id, *s_instruction, *s_error, *s_params;
static unsigned short crc_table[256];

static void
make_crc_table(void)
{
    /* CRC-16 of Protocol 2.0: poly 0x8005, init 0, not reflected. */
    for (int byte = 0; byte < 256; byte++) {
        unsigned int crc = (unsigned int)byte << 8;
        for (int bit = 0; bit < 8; bit++)
            crc = (crc & 0x8000) ? ((crc << 1) ^ 0x8005) : (crc << 1);
        crc_table[byte] = (unsigned short)(crc & 0xFFFF);
    }
}

static unsigned int
crc16(const unsigned char *data, Py_ssize_t size)
{
    unsigned int crc = 0;
    for (Py_ssize_t i = 0; i < size; i++)
        crc = ((crc << 8) & 0xFFFF) ^ crc_table[((crc >> 8) ^ data[i]) & 0xFF];
    return crc;
}

/* FF FF FD FD wholly inside data[0:size]? */
static int
has_stuffing(const unsigned char *data, Py_ssize_t size)
{
    for (Py_ssize_t i = 0; i + 4 <= size; i++) {
        if (data[i] == 0xFF && data[i + 1] == 0xFF && data[i + 2] == 0xFD && data[i + 3] == 0xFD)
            return 1;
    }
    return 0;
}

static PyObject *
new_instance(PyObject *type)
{
    /* object.__new__(type): no __init__, as the Python parser builds its events */
    return PyBaseObject_Type.tp_new((PyTypeObject *)type, empty_args, NULL);
}

static int
set_field(PyObject *obj, PyObject *name, PyObject *value)
{
    /* object.__setattr__: the dataclasses are frozen. Steals a reference to value. */
    if (value == NULL)
        return -1;
    int failed = PyObject_GenericSetAttr(obj, name, value);
    Py_DECREF(value);
    return failed;
}

/* body = unstuff(data[0:size]) as the Python parser computes it */
static PyObject *
unstuffed(const unsigned char *data, Py_ssize_t size)
{
    PyObject *span = PyBytes_FromStringAndSize((const char *)data, size);
    if (span == NULL)
        return NULL;
    PyObject *body = PyObject_CallFunctionObjArgs(unstuff_func, span, NULL);
    Py_DECREF(span);
    if (body != NULL && !PyBytes_Check(body)) {
        PyErr_SetString(PyExc_TypeError, "unstuff() must return bytes");
        Py_CLEAR(body);
    }
    return body;
}

static PyObject *
tail(PyObject *body, Py_ssize_t start)
{
    Py_ssize_t size = PyBytes_GET_SIZE(body);
    if (start > size)
        start = size;
    return PyBytes_FromStringAndSize(PyBytes_AS_STRING(body) + start, size - start);
}

static PyObject *
build_packet(const unsigned char *buf, Py_ssize_t p, Py_ssize_t stop, int stuffed)
{
    unsigned int servo_id = buf[p + 4];
    unsigned int instruction = buf[p + 7];
    PyObject *packet, *body = NULL;
    if (stuffed) {
        body = unstuffed(buf + p + 7, stop - (p + 7));
        if (body == NULL)
            return NULL;
    }
    if (instruction == 0x55) {
        packet = new_instance(status_type);
        if (packet == NULL)
            goto fail;
        if (set_field(packet, s_servo_id, PyLong_FromUnsignedLong(servo_id)) < 0)
            goto fail;
        if (stuffed) {
            if (PyBytes_GET_SIZE(body) < 2) {
                PyErr_SetString(PyExc_ValueError, "unstuffed status body too short");
                goto fail;
            }
            if (set_field(packet, s_error, PyLong_FromUnsignedLong((unsigned char)PyBytes_AS_STRING(body)[1])) < 0
                || set_field(packet, s_params, tail(body, 2)) < 0)
                goto fail;
        }
        else if (set_field(packet, s_error, PyLong_FromUnsignedLong(buf[p + 8])) < 0
                 || set_field(packet, s_params, PyBytes_FromStringAndSize((const char *)buf + p + 9, stop - (p + 9))) < 0)
            goto fail;
    }
    else {
        packet = new_instance(instruction_type);
        if (packet == NULL)
            goto fail;
        if (set_field(packet, s_servo_id, PyLong_FromUnsignedLong(servo_id)) < 0
            || set_field(packet, s_instruction, PyLong_FromUnsignedLong(instruction)) < 0
            || set_field(packet, s_params, stuffed ? tail(body, 1)
                         : PyBytes_FromStringAndSize((const char *)buf + p + 8, stop - (p + 8))) < 0)
            goto fail;
    }
    Py_XDECREF(body);
    return packet;
fail:
    Py_XDECREF(body);
    Py_XDECREF(packet);
    return NULL;
}

static PyObject *
take_frames(PyObject *module, PyObject *args)
{
    (void)module;
    PyObject *buffer, *events;
    Py_ssize_t pos, base, max_length;
    if (!PyArg_ParseTuple(args, "O!nnnO!:take_frames", &PyBytes_Type, &buffer, &pos, &base, &max_length,
                          &PyList_Type, &events))
        return NULL;
    if (frame_type == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "configure() was not called");
        return NULL;
    }
    const unsigned char *buf = (const unsigned char *)PyBytes_AS_STRING(buffer);
    Py_ssize_t n = PyBytes_GET_SIZE(buffer);
    if (pos < 0 || pos > n) {
        PyErr_SetString(PyExc_ValueError, "position outside the buffer");
        return NULL;
    }
    for (;;) {
        Py_ssize_t p = pos;
        if (p + 8 > n)
            break;
        if (buf[p] != 0xFF || buf[p + 1] != 0xFF || buf[p + 2] != 0xFD || buf[p + 3] != 0x00)
            break;
        unsigned int servo_id = buf[p + 4];
        unsigned int instruction = buf[p + 7];
        Py_ssize_t length = (Py_ssize_t)buf[p + 5] | ((Py_ssize_t)buf[p + 6] << 8);
        if (servo_id == 0xFD || servo_id == 0xFF)
            break;
        if (length < 3 || (length < 4 && instruction == 0x55) || length > max_length)
            break;
        Py_ssize_t end = p + 7 + length;
        if (end > n)
            break;
        Py_ssize_t stop = end - 2;
        if (crc16(buf + p, stop - p) != ((unsigned int)buf[stop] | ((unsigned int)buf[stop + 1] << 8)))
            break;
        /* a Fast Sync/Bulk Read reply (status from 0xFE) is sent unstuffed */
        int stuffed = !(instruction == 0x55 && servo_id == 0xFE) && has_stuffing(buf + p + 7, stop - (p + 7));
        PyObject *packet = build_packet(buf, p, stop, stuffed);
        if (packet == NULL)
            return NULL;
        PyObject *frame = new_instance(frame_type);
        if (frame == NULL) {
            Py_DECREF(packet);
            return NULL;
        }
        if (set_field(frame, s_packet, packet) < 0  /* steals packet */
            || set_field(frame, s_raw, PyBytes_FromStringAndSize((const char *)buf + p, end - p)) < 0
            || set_field(frame, s_offset, PyLong_FromSsize_t(base + p)) < 0
            || set_field(frame, s_stuffed, PyBool_FromLong(stuffed)) < 0
            || PyList_Append(events, frame) < 0) {
            Py_DECREF(frame);
            return NULL;
        }
        Py_DECREF(frame);
        pos = end;
    }
    return PyLong_FromSsize_t(pos);
}

static PyObject *
configure(PyObject *module, PyObject *args)
{
    (void)module;
    PyObject *frame, *instruction, *status, *unstuff;
    if (!PyArg_ParseTuple(args, "O!O!O!O:configure", &PyType_Type, &frame, &PyType_Type, &instruction,
                          &PyType_Type, &status, &unstuff))
        return NULL;
    if (!PyCallable_Check(unstuff)) {
        PyErr_SetString(PyExc_TypeError, "unstuff must be callable");
        return NULL;
    }
    Py_INCREF(frame);
    Py_INCREF(instruction);
    Py_INCREF(status);
    Py_INCREF(unstuff);
    Py_XSETREF(frame_type, frame);
    Py_XSETREF(instruction_type, instruction);
    Py_XSETREF(status_type, status);
    Py_XSETREF(unstuff_func, unstuff);
    Py_RETURN_NONE;
}

static PyObject *
crc16_py(PyObject *module, PyObject *args)
{
    (void)module;
    Py_buffer data;
    if (!PyArg_ParseTuple(args, "y*:crc16", &data))
        return NULL;
    unsigned int crc = crc16((const unsigned char *)data.buf, data.len);
    PyBuffer_Release(&data);
    return PyLong_FromUnsignedLong(crc);
}

static PyMethodDef methods[] = {
    {"take_frames", take_frames, METH_VARARGS,
     "take_frames(buffer, pos, base, max_length, events) -> int\n\n"
     "Append a Frame for each clean packet from buffer[pos:] on; return where the run ends."},
    {"configure", configure, METH_VARARGS,
     "configure(Frame, InstructionPacket, StatusPacket, unstuff): the classes and function to build with."},
    {"crc16", crc16_py, METH_VARARGS, "crc16(data) -> int: the Protocol 2.0 CRC (for tests)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "_dxlcli_speedups", "Optional C speed-up of dxlcli: the stream parser.", -1, methods,
    NULL, NULL, NULL, NULL,
};

#define INTERN(var, text) if ((var = PyUnicode_InternFromString(text)) == NULL) return NULL

PyMODINIT_FUNC
PyInit__dxlcli_speedups(void)
{
    make_crc_table();
    INTERN(s_packet, "packet");
    INTERN(s_raw, "raw");
    INTERN(s_offset, "offset");
    INTERN(s_stuffed, "stuffed");
    INTERN(s_servo_id, "servo_id");
    INTERN(s_instruction, "instruction");
    INTERN(s_error, "error");
    INTERN(s_params, "params");
    if ((empty_args = PyTuple_New(0)) == NULL)
        return NULL;
    PyObject *module = PyModule_Create(&module_def);
    if (module == NULL)
        return NULL;
    if (PyModule_AddStringConstant(module, "SOURCE_HASH", SOURCE_HASH) < 0) {
        Py_DECREF(module);
        return NULL;
    }
    return module;
}
