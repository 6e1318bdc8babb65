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
 * A second job, for --summary (dxlcli.capture.counting): count_frames()
 * walks the same run of clean packets but, while no event is pending,
 * counts the common ones instead of building them: a 2.0 instruction (the
 * replies it implies, by the rules of capture.pairing.expected_replies, from
 * tables given to configure_counting) and the reply next in order of the
 * open exchange. It stops at anything else (a stuffed packet, a reply out of
 * order, a CRC Error status, a broadcast Ping), builds that one packet as a
 * Frame, and returns: the parser hands it to the Python code before going
 * on (and with an event pending, this is take_frames). Its state is the
 * Python counting path's own (a list, see counting.py), so either may carry
 * on where the other stopped. tests/capture/test_counting.py holds the
 * counts equal to the general path's.
 *
 * A third, for the output of repeated shapes (dxlcli.capture.shapes):
 * fill_template() writes a template's literal parts and the text of each
 * value into one string (str() of the value, but bytes as upper-case hex
 * with spaces, whole or cut at byte bounds), so no format is scanned and
 * no hex text is made per field. tests/protocol/test_speedups.py holds it
 * to its Python definition; tests/capture/test_shapes.py and
 * test_templated.py hold the output equal to the general path's.
 *
 * SOURCE_HASH is baked in by setup.py (the hash of this file, see
 * dxlcli.protocol.accel.source_hash): a build from other sources is not used.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <string.h>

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
bytes_at(const unsigned char *data, Py_ssize_t size)
{
    return PyBytes_FromStringAndSize((const char *)data, size);
}

/* A Frame of the clean packet buf[p:end], as take_frames builds it. */
static PyObject *
frame_of(const unsigned char *buf, Py_ssize_t p, Py_ssize_t end, Py_ssize_t base, int stuffed)
{
    PyObject *packet = build_packet(buf, p, end - 2, stuffed);
    if (packet == NULL)
        return NULL;
    PyObject *frame = new_instance(frame_type);
    if (frame == NULL) {
        Py_DECREF(packet);
        return NULL;
    }
    if (set_field(frame, s_packet, packet) < 0 || set_field(frame, s_raw, bytes_at(buf + p, end - p)) < 0
        || set_field(frame, s_offset, PyLong_FromSsize_t(base + p)) < 0 || set_field(frame, s_stuffed, PyBool_FromLong(stuffed)) < 0) {
        Py_DECREF(frame);
        return NULL;
    }
    return frame;
}

/* Where the clean packet at buf[p] ends (header, ID, length and CRC good, all of it in buf[0:n]), with
 * *stuffed set; -1 when buf[p] starts no such packet (the Python parser says why). */
static Py_ssize_t
clean_packet_end(const unsigned char *buf, Py_ssize_t p, Py_ssize_t n, Py_ssize_t max_length, int *stuffed)
{
    if (p + 8 > n || buf[p] != 0xFF || buf[p + 1] != 0xFF || buf[p + 2] != 0xFD || buf[p + 3] != 0x00)
        return -1;
    unsigned int servo_id = buf[p + 4], instruction = buf[p + 7];
    Py_ssize_t length = (Py_ssize_t)buf[p + 5] | ((Py_ssize_t)buf[p + 6] << 8);
    if (servo_id == 0xFD || servo_id == 0xFF || length < 3 || (length < 4 && instruction == 0x55) || length > max_length)
        return -1;
    Py_ssize_t end = p + 7 + length;
    if (end > n)
        return -1;
    Py_ssize_t stop = end - 2;
    if (crc16(buf + p, stop - p) != ((unsigned int)buf[stop] | ((unsigned int)buf[stop + 1] << 8)))
        return -1;
    /* a Fast Sync/Bulk Read reply (status from 0xFE) is sent unstuffed */
    *stuffed = !(instruction == 0x55 && servo_id == 0xFE) && has_stuffing(buf + p + 7, stop - (p + 7));
    return end;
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
        int stuffed;
        Py_ssize_t end = clean_packet_end(buf, p, n, max_length, &stuffed);
        if (end < 0)
            break;
        PyObject *frame = frame_of(buf, p, end, base, stuffed);
        if (frame == NULL || PyList_Append(events, frame) < 0) {
            Py_XDECREF(frame);
            return NULL;
        }
        Py_DECREF(frame);
        pos = end;
    }
    return PyLong_FromSsize_t(pos);
}

/* ---------------------------------------------------------------- counting (--summary) */
enum { KIND_NONE = 0, KIND_ONE = 1, KIND_PER_ID = 2, KIND_COMBINED = 3, KIND_UNKNOWN = 4 };
static unsigned char reply_kind[256], is_read_code[256];
static int counting_ready = 0, sync_read_code = 0x82, ping_code = 0x01;
#define MAX_EXPECTED 256
enum { ST_FAST, ST_LAST, ST_INDEX, ST_SIZE, ST_COUNT, ST_SENT, ST_STATUS, ST_WRITES, ST_RETRIES, ST_MISSING, ST_SLOTS };

/* counter[key] += by, on a dict of int -> int (a Counter) */
static int
bump(PyObject *counter, long key, long by)
{
    PyObject *k = PyLong_FromLong(key);
    if (k == NULL)
        return -1;
    PyObject *old = PyDict_GetItemWithError(counter, k);
    long value = by;
    if (old != NULL)
        value += PyLong_AsLong(old);
    else if (PyErr_Occurred()) {
        Py_DECREF(k);
        return -1;
    }
    PyObject *v = PyLong_FromLong(value);
    int failed = v == NULL || PyDict_SetItem(counter, k, v) < 0;
    Py_XDECREF(v);
    Py_DECREF(k);
    return failed ? -1 : 0;
}

typedef struct {
    /* the open exchange: its request is in the buffer (frame == NULL) or was handed in (frame, raw) */
    int open;
    PyObject *frame, *raw;
    const unsigned char *request;
    Py_ssize_t request_size, request_at;
    long request_index;
    int retry, is_read;
    unsigned char expected[MAX_EXPECTED];
    Py_ssize_t expected_count, answered;
    /* the last instruction: its bytes in the buffer (last_raw == NULL) or an object handed in */
    int has_last;
    PyObject *last_raw;
    const unsigned char *last;
    Py_ssize_t last_size, last_at;
    int last_failed;
    long last_index;
} CountState;

/* The IDs a good 2.0 instruction implies replies from, in order (capture.pairing.expected_replies);
 * -1 for a broadcast Ping (anyone may answer: the Python code's case) or more IDs than we keep. */
static Py_ssize_t
implied(const unsigned char *packet, Py_ssize_t params_size, unsigned char *out)
{
    unsigned int servo_id = packet[4], code = packet[7];
    const unsigned char *params = packet + 8;
    Py_ssize_t count = 0;
    switch (reply_kind[code]) {
    case KIND_UNKNOWN:
        if (servo_id == 0xFE)
            return 0;
        out[0] = (unsigned char)servo_id;
        return 1;
    case KIND_ONE:
        if (servo_id == 0xFE)
            return code == (unsigned int)ping_code ? -1 : 0;
        out[0] = (unsigned char)servo_id;
        return 1;
    case KIND_PER_ID:
        if (code == (unsigned int)sync_read_code) {
            if (params_size < 5)
                return 0;
            count = params_size - 4;
            if (count > MAX_EXPECTED)
                return -1;
            memcpy(out, params + 4, (size_t)count);
            return count;
        }
        if (params_size == 0 || params_size % 5)
            return 0;
        count = params_size / 5;
        if (count > MAX_EXPECTED)
            return -1;
        for (Py_ssize_t i = 0; i < count; i++)
            out[i] = params[5 * i];
        return count;
    case KIND_COMBINED:
        out[0] = 0xFE;
        return 1;
    default:
        return 0;
    }
}

/* servo_id in set (add: set.add(servo_id) instead); -1 on error */
static int
set_member(PyObject *set, unsigned int servo_id, int add)
{
    PyObject *key = PyLong_FromUnsignedLong(servo_id);
    if (key == NULL)
        return -1;
    int result = add ? PySet_Add(set, key) : PySet_Contains(set, key);
    Py_DECREF(key);
    return result;
}

/* Close the open exchange (capture.counting.CountingStream._close_fast): count the request, its retry and
 * the replies that never came; it becomes the last instruction. */
static int
close_exchange(CountState *st, long long *sent, PyObject **slots, long long *size, long long *count)
{
    const unsigned char *request = st->request;
    unsigned int servo_id = request[4], code = request[7];
    sent[(servo_id << 8) | code]++;
    *size += st->request_size;
    *count += 1;
    if (st->retry && bump(slots[ST_RETRIES], servo_id, 1) < 0)
        return -1;
    int failed = 0;
    for (Py_ssize_t i = st->answered; i < st->expected_count; i++) {
        unsigned int missing = st->expected[i];
        int asked = st->is_read;
        if (!asked) {
            asked = set_member(slots[ST_WRITES], missing, 0);
            if (asked < 0)
                return -1;
        }
        if (asked) {
            if (bump(slots[ST_MISSING], missing, 1) < 0)
                return -1;
            failed = 1;
        }
    }
    Py_XSETREF(st->last_raw, st->raw);  /* the request's bytes object, if it was handed in (else NULL) */
    st->raw = NULL;
    Py_CLEAR(st->frame);
    st->has_last = 1;
    st->last = request;
    st->last_size = st->request_size;
    st->last_at = st->request_at;
    st->last_failed = failed;
    st->last_index = st->request_index;
    st->open = 0;
    return 0;
}

/* Read the state list the Python code keeps (counting.py, CountingStream._state) into st. */
static int
load_state(PyObject **slots, CountState *st)
{
    memset(st, 0, sizeof(*st));
    PyObject *fast = slots[ST_FAST];
    if (fast != Py_None) {
        /* (request frame, its index, retry, expected IDs, how many answered, is a read) */
        if (!PyTuple_Check(fast) || PyTuple_GET_SIZE(fast) != 6)
            return 1;
        PyObject *expected = PyTuple_GET_ITEM(fast, 3);
        if (!PyTuple_Check(expected) || PyTuple_GET_SIZE(expected) > MAX_EXPECTED)
            return 1;
        PyObject *raw = PyObject_GetAttr(PyTuple_GET_ITEM(fast, 0), s_raw);
        if (raw == NULL)
            return -1;
        if (!PyBytes_Check(raw) || PyBytes_GET_SIZE(raw) < 10) {
            Py_DECREF(raw);
            return 1;
        }
        st->expected_count = PyTuple_GET_SIZE(expected);
        for (Py_ssize_t i = 0; i < st->expected_count; i++) {
            long id = PyLong_AsLong(PyTuple_GET_ITEM(expected, i));
            if (id < 0 || id > 255) {
                Py_DECREF(raw);
                return PyErr_Occurred() ? -1 : 1;
            }
            st->expected[i] = (unsigned char)id;
        }
        st->open = 1;
        st->raw = raw;
        st->frame = PyTuple_GET_ITEM(fast, 0);
        Py_INCREF(st->frame);
        st->request = (const unsigned char *)PyBytes_AS_STRING(raw);
        st->request_size = PyBytes_GET_SIZE(raw);
        st->request_at = -1;
        st->request_index = PyLong_AsLong(PyTuple_GET_ITEM(fast, 1));
        st->retry = PyObject_IsTrue(PyTuple_GET_ITEM(fast, 2));
        st->answered = PyLong_AsSsize_t(PyTuple_GET_ITEM(fast, 4));
        st->is_read = PyObject_IsTrue(PyTuple_GET_ITEM(fast, 5));
        if (PyErr_Occurred())
            return -1;
    }
    PyObject *last = slots[ST_LAST];
    if (last != Py_None) {
        /* (raw, failed, index) */
        if (!PyTuple_Check(last) || PyTuple_GET_SIZE(last) != 3 || !PyBytes_Check(PyTuple_GET_ITEM(last, 0)))
            return 1;
        st->has_last = 1;
        st->last_raw = PyTuple_GET_ITEM(last, 0);
        Py_INCREF(st->last_raw);
        st->last = (const unsigned char *)PyBytes_AS_STRING(st->last_raw);
        st->last_size = PyBytes_GET_SIZE(st->last_raw);
        st->last_at = -1;
        st->last_failed = PyObject_IsTrue(PyTuple_GET_ITEM(last, 1));
        st->last_index = PyLong_AsLong(PyTuple_GET_ITEM(last, 2));
        if (PyErr_Occurred())
            return -1;
    }
    return 0;
}

static void
clear_state(CountState *st)
{
    Py_CLEAR(st->frame);
    Py_CLEAR(st->raw);
    Py_CLEAR(st->last_raw);
}

/* Write st back into the state list; what is still in the buffer becomes objects. */
static int
store_state(PyObject *state, CountState *st, const unsigned char *buf, Py_ssize_t base, long index)
{
    PyObject *fast = Py_None, *last = Py_None;
    Py_INCREF(Py_None);
    Py_INCREF(Py_None);
    if (st->open) {
        PyObject *frame = st->frame;
        if (frame == NULL)
            frame = frame_of(buf, st->request_at, st->request_at + st->request_size, base, 0);
        else
            Py_INCREF(frame);
        PyObject *expected = frame == NULL ? NULL : PyTuple_New(st->expected_count);
        for (Py_ssize_t i = 0; expected != NULL && i < st->expected_count; i++)
            PyTuple_SET_ITEM(expected, i, PyLong_FromUnsignedLong(st->expected[i]));
        if (expected == NULL) {
            Py_XDECREF(frame);
            goto fail;
        }
        Py_DECREF(fast);
        fast = Py_BuildValue("(NlNNnN)", frame, st->request_index, PyBool_FromLong(st->retry), expected, st->answered,
                             PyBool_FromLong(st->is_read));
        if (fast == NULL)
            goto fail;
    }
    if (st->has_last) {
        PyObject *raw = st->last_raw;
        if (raw == NULL)
            raw = bytes_at(buf + st->last_at, st->last_size);
        else
            Py_INCREF(raw);
        if (raw == NULL)
            goto fail;
        Py_DECREF(last);
        last = Py_BuildValue("(NNl)", raw, PyBool_FromLong(st->last_failed), st->last_index);
        if (last == NULL)
            goto fail;
    }
    PyObject *index_value = PyLong_FromLong(index);
    if (index_value == NULL)
        goto fail;
    if (PyList_SetItem(state, ST_FAST, fast) < 0 || PyList_SetItem(state, ST_LAST, last) < 0
        || PyList_SetItem(state, ST_INDEX, index_value) < 0)
        return -1;  /* (SetItem steals, even when it fails) */
    return 0;
fail:
    Py_XDECREF(fast);
    Py_XDECREF(last);
    return -1;
}

static PyObject *
count_frames(PyObject *module, PyObject *args)
{
    PyObject *buffer, *events, *state;
    Py_ssize_t pos, base, max_length;
    if (!PyArg_ParseTuple(args, "O!nnnO!O!:count_frames", &PyBytes_Type, &buffer, &pos, &base, &max_length,
                          &PyList_Type, &events, &PyList_Type, &state))
        return NULL;
    if (PyList_GET_SIZE(events) || !counting_ready || PyList_GET_SIZE(state) != ST_SLOTS) {
        /* an event is pending: the Python code must see it before anything later is counted */
        PyObject *take_args = Py_BuildValue("(OnnnO)", buffer, pos, base, max_length, events);
        if (take_args == NULL)
            return NULL;
        PyObject *taken = take_frames(module, take_args);
        Py_DECREF(take_args);
        return taken;
    }
    PyObject *slots[ST_SLOTS];
    for (int i = 0; i < ST_SLOTS; i++)
        slots[i] = PyList_GET_ITEM(state, i);
    if (!PySet_Check(slots[ST_WRITES]) || !PyDict_Check(slots[ST_RETRIES]) || !PyDict_Check(slots[ST_MISSING])) {
        PyErr_SetString(PyExc_TypeError, "count_frames: the state's set or counters are of the wrong type");
        return NULL;
    }
    Py_buffer sent_view, status_view;
    if (PyObject_GetBuffer(slots[ST_SENT], &sent_view, PyBUF_WRITABLE) < 0)
        return NULL;
    if (PyObject_GetBuffer(slots[ST_STATUS], &status_view, PyBUF_WRITABLE) < 0) {
        PyBuffer_Release(&sent_view);
        return NULL;
    }
    PyObject *result = NULL;
    CountState st;
    int loaded = load_state(slots, &st);
    if (loaded != 0 || sent_view.len != 65536 * (Py_ssize_t)sizeof(long long) || status_view.len != sent_view.len) {
        clear_state(&st);
        PyBuffer_Release(&sent_view);
        PyBuffer_Release(&status_view);
        if (loaded < 0)
            return NULL;
        if (loaded == 0) {
            PyErr_SetString(PyExc_ValueError, "count_frames: the counters must be 65536 long longs");
            return NULL;
        }
        return PyLong_FromSsize_t(pos);  /* a state we do not keep: nothing counted here */
    }
    long long *sent = (long long *)sent_view.buf, *status = (long long *)status_view.buf;
    long index = PyLong_AsLong(slots[ST_INDEX]);
    long long size = 0, count = 0;
    const unsigned char *buf = (const unsigned char *)PyBytes_AS_STRING(buffer);
    Py_ssize_t n = PyBytes_GET_SIZE(buffer);
    unsigned char implied_ids[MAX_EXPECTED];
    if (PyErr_Occurred() || pos < 0 || pos > n) {
        if (!PyErr_Occurred())
            PyErr_SetString(PyExc_ValueError, "position outside the buffer");
        goto done;
    }
    Py_ssize_t clean_end = -1;  /* where the clean packet this stopped at ends (-1: it stopped at no such packet) */
    int clean_stuffed = 0;
    for (;;) {
        Py_ssize_t p = pos;
        clean_end = clean_packet_end(buf, p, n, max_length, &clean_stuffed);
        if (clean_end < 0)
            break;
        /* the packet is clean: one this does not count is built as an event (see below) */
        Py_ssize_t end = clean_end, stop = end - 2;
        unsigned int servo_id = buf[p + 4], instruction = buf[p + 7];
        if (clean_stuffed)
            break;  /* stuffed: left to the Python code */
        if (instruction == 0x55) {
            unsigned int error = buf[p + 8];
            if (!st.open || st.answered >= st.expected_count || st.expected[st.answered] != servo_id || (error & 0x7F) == 0x03)
                break;
            clean_end = -1;
            status[(servo_id << 8) | error]++;
            size += end - p;
            count++;
            index++;
            st.answered++;
            if (!st.is_read && set_member(slots[ST_WRITES], servo_id, 1) < 0)
                goto done;
            if (st.answered == st.expected_count) {
                if (close_exchange(&st, sent, slots, &size, &count) < 0)
                    goto done;
                /* every reply came: not failed (a CRC Error status is not counted here) */
            }
            pos = end;
            continue;
        }
        Py_ssize_t expected = implied(buf + p, stop - (p + 8), implied_ids);
        if (expected < 0)
            break;  /* a broadcast Ping, or more IDs than kept: the Python code's */
        clean_end = -1;
        if (st.open && close_exchange(&st, sent, slots, &size, &count) < 0)
            goto done;
        Py_ssize_t raw_size = end - p;
        int retry = st.has_last && st.last_failed && st.last_size == raw_size && memcmp(st.last, buf + p, (size_t)raw_size) == 0;
        if (expected == 0) {  /* nothing to wait for: counted now */
            sent[(servo_id << 8) | instruction]++;
            size += raw_size;
            count++;
            if (retry && bump(slots[ST_RETRIES], servo_id, 1) < 0)
                goto done;
            Py_CLEAR(st.last_raw);
            st.has_last = 1;
            st.last = buf + p;
            st.last_size = raw_size;
            st.last_at = p;
            st.last_failed = 0;
            st.last_index = index;
        }
        else {
            st.open = 1;
            st.request = buf + p;
            st.request_size = raw_size;
            st.request_at = p;
            st.request_index = index;
            st.retry = retry;
            st.is_read = is_read_code[instruction];
            memcpy(st.expected, implied_ids, (size_t)expected);
            st.expected_count = expected;
            st.answered = 0;
        }
        index++;
        pos = end;
    }
    if (store_state(state, &st, buf, base, index) < 0)
        goto done;
    {
        PyObject *added = PyLong_FromLongLong(size), *counted = PyLong_FromLongLong(count);
        PyObject *new_size = added ? PyNumber_Add(PyList_GET_ITEM(state, ST_SIZE), added) : NULL;
        PyObject *new_count = counted ? PyNumber_Add(PyList_GET_ITEM(state, ST_COUNT), counted) : NULL;
        Py_XDECREF(added);
        Py_XDECREF(counted);
        if (new_size == NULL || new_count == NULL) {
            Py_XDECREF(new_size);
            Py_XDECREF(new_count);
            goto done;
        }
        PyList_SetItem(state, ST_SIZE, new_size);
        PyList_SetItem(state, ST_COUNT, new_count);
    }
    result = PyLong_FromSsize_t(pos);
done:
    clear_state(&st);
    PyBuffer_Release(&sent_view);
    PyBuffer_Release(&status_view);
    if (result == NULL || clean_end < 0)
        return result;
    /* stopped at a clean packet this does not count: that one packet becomes an event, and the parser
     * hands it to the Python code before anything after it is counted */
    Py_DECREF(result);
    PyObject *frame = frame_of(buf, pos, clean_end, base, clean_stuffed);
    if (frame == NULL || PyList_Append(events, frame) < 0) {
        Py_XDECREF(frame);
        return NULL;
    }
    Py_DECREF(frame);
    return PyLong_FromSsize_t(clean_end);
}

static PyObject *
configure_counting(PyObject *module, PyObject *args)
{
    (void)module;
    Py_buffer kinds, reads;
    int sync_read, ping;
    if (!PyArg_ParseTuple(args, "y*y*ii:configure_counting", &kinds, &reads, &sync_read, &ping))
        return NULL;
    if (kinds.len != 256 || reads.len != 256) {
        PyBuffer_Release(&kinds);
        PyBuffer_Release(&reads);
        PyErr_SetString(PyExc_ValueError, "configure_counting: two tables of 256 bytes");
        return NULL;
    }
    memcpy(reply_kind, kinds.buf, 256);
    memcpy(is_read_code, reads.buf, 256);
    sync_read_code = sync_read;
    ping_code = ping;
    counting_ready = 1;
    PyBuffer_Release(&kinds);
    PyBuffer_Release(&reads);
    Py_RETURN_NONE;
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

/* ------------------------------------------------------------------ template filling (capture.shapes) */

#define FILL_SLOTS 96  /* slots kept on the stack; a template with more (a Sync Write to many IDs) takes the heap */

typedef struct {
    PyObject *text;  /* a str (a new reference), or NULL for digits or hex */
    const unsigned char *hex;  /* bytes shown as hex (borrowed from the values), or NULL */
    char digits[24];
    Py_ssize_t length;
} slot_text;

static const char upper_hex[] = "0123456789ABCDEF";

/* bytes as "FF FD 00" (bytes.hex(" ").upper()) into out */
static void
write_hex(Py_UCS1 *out, const unsigned char *data, Py_ssize_t size)
{
    for (Py_ssize_t i = 0; i < size; i++) {
        if (i)
            *out++ = ' ';
        *out++ = (Py_UCS1)upper_hex[data[i] >> 4];
        *out++ = (Py_UCS1)upper_hex[data[i] & 15];
    }
}

/* a slot's text as a new str (the join below) */
static PyObject *
slot_str(slot_text *slot)
{
    if (slot->text != NULL) {
        Py_INCREF(slot->text);
        return slot->text;
    }
    if (slot->hex == NULL)
        return PyUnicode_FromStringAndSize(slot->digits, slot->length);
    PyObject *text = PyUnicode_New(slot->length, 127);
    if (text != NULL)
        write_hex(PyUnicode_1BYTE_DATA(text), slot->hex, (slot->length + 1) / 3);
    return text;
}

/* fill_template(literals, indices, values): literals[0] + text(values[indices[0]]) + literals[1] + ..., where
   text is str() but for bytes, shown as upper-case hex with spaces; an index (i, start, stop) shows
   values[i][start:stop] of a bytes value: a template's filling without scanning a format */
static PyObject *
fill_template(PyObject *module, PyObject *const *args, Py_ssize_t nargs)
{
    (void)module;
    if (nargs != 3 || !PyTuple_CheckExact(args[0]) || !PyTuple_CheckExact(args[1]) || !PyTuple_CheckExact(args[2])) {
        PyErr_SetString(PyExc_TypeError, "fill_template(literals, indices, values): three tuples");
        return NULL;
    }
    PyObject *literals = args[0], *indices = args[1], *values = args[2];
    Py_ssize_t slots = PyTuple_GET_SIZE(indices), count = PyTuple_GET_SIZE(values);
    if (PyTuple_GET_SIZE(literals) != slots + 1) {
        PyErr_SetString(PyExc_ValueError, "fill_template: one literal more than slots");
        return NULL;
    }
    slot_text on_stack[FILL_SLOTS];
    slot_text *texts = on_stack;
    if (slots > FILL_SLOTS && (texts = PyMem_New(slot_text, slots)) == NULL)
        return PyErr_NoMemory();
    Py_ssize_t total = 0, made = 0;
    int ascii = 1;
    PyObject *result = NULL;
    for (Py_ssize_t i = 0; i <= slots; i++) {
        PyObject *literal = PyTuple_GET_ITEM(literals, i);
        if (!PyUnicode_CheckExact(literal)) {
            PyErr_SetString(PyExc_TypeError, "fill_template: literals are str");
            goto done;
        }
        total += PyUnicode_GET_LENGTH(literal);
        ascii = ascii && PyUnicode_IS_ASCII(literal);
    }
    for (; made < slots; made++) {
        slot_text *slot = &texts[made];
        PyObject *where = PyTuple_GET_ITEM(indices, made);
        Py_ssize_t at, start = 0, stop = PY_SSIZE_T_MAX;
        int cut = PyTuple_CheckExact(where);
        slot->text = NULL;
        slot->hex = NULL;
        if (cut) {  /* (index, start, stop): part of a bytes value, start and stop ints or None */
            PyObject *from, *to;
            if (PyTuple_GET_SIZE(where) != 3) {
                PyErr_SetString(PyExc_ValueError, "fill_template: a cut is (index, start, stop)");
                goto done;
            }
            at = PyLong_AsSsize_t(PyTuple_GET_ITEM(where, 0));
            from = PyTuple_GET_ITEM(where, 1);
            to = PyTuple_GET_ITEM(where, 2);
            if ((from != Py_None && (start = PyLong_AsSsize_t(from)) == -1 && PyErr_Occurred())
                || (to != Py_None && (stop = PyLong_AsSsize_t(to)) == -1 && PyErr_Occurred()))
                goto done;
        } else {
            at = PyLong_AsSsize_t(where);
        }
        if (at < 0 || at >= count) {
            if (!PyErr_Occurred())
                PyErr_SetString(PyExc_IndexError, "fill_template: index out of range");
            goto done;
        }
        PyObject *value = PyTuple_GET_ITEM(values, at);
        if (cut) {
            if (!PyBytes_CheckExact(value)) {
                PyErr_SetString(PyExc_TypeError, "fill_template: only bytes are cut");
                goto done;
            }
            Py_ssize_t size = PySlice_AdjustIndices(PyBytes_GET_SIZE(value), &start, &stop, 1);
            slot->hex = (const unsigned char *)PyBytes_AS_STRING(value) + start;
            slot->length = size ? 3 * size - 1 : 0;
            total += slot->length;
            continue;
        }
        if (PyLong_CheckExact(value)) {
            int overflow = 0;
            long long number = PyLong_AsLongLongAndOverflow(value, &overflow);
            if (!overflow && !(number == -1 && PyErr_Occurred())) {
                char backwards[24];
                Py_ssize_t n = 0;
                unsigned long long magnitude = number < 0 ? 0ULL - (unsigned long long)number : (unsigned long long)number;
                do {
                    backwards[n++] = (char)('0' + magnitude % 10);
                    magnitude /= 10;
                } while (magnitude);
                Py_ssize_t length = 0;
                if (number < 0)
                    slot->digits[length++] = '-';
                while (n)
                    slot->digits[length++] = backwards[--n];
                slot->length = length;
                total += length;
                continue;
            }
            PyErr_Clear();
        }
        if (PyBytes_CheckExact(value)) {
            Py_ssize_t size = PyBytes_GET_SIZE(value);
            slot->hex = (const unsigned char *)PyBytes_AS_STRING(value);
            slot->length = size ? 3 * size - 1 : 0;
            total += slot->length;
            continue;
        }
        if (PyUnicode_CheckExact(value)) {
            Py_INCREF(value);
            slot->text = value;
        } else if ((slot->text = PyObject_Str(value)) == NULL) {
            goto done;
        }
        slot->length = PyUnicode_GET_LENGTH(slot->text);
        total += slot->length;
        ascii = ascii && PyUnicode_IS_ASCII(slot->text);
    }
    if (ascii) {  /* one allocation, each piece copied in */
        if ((result = PyUnicode_New(total, 127)) == NULL)
            goto done;
        Py_UCS1 *out = PyUnicode_1BYTE_DATA(result);
        for (Py_ssize_t i = 0; i <= slots; i++) {
            PyObject *literal = PyTuple_GET_ITEM(literals, i);
            Py_ssize_t length = PyUnicode_GET_LENGTH(literal);
            memcpy(out, PyUnicode_1BYTE_DATA(literal), length);
            out += length;
            if (i < slots) {
                slot_text *slot = &texts[i];
                if (slot->hex != NULL)
                    write_hex(out, slot->hex, (slot->length + 1) / 3);
                else
                    memcpy(out, slot->text != NULL ? (const char *)PyUnicode_1BYTE_DATA(slot->text) : slot->digits, slot->length);
                out += slot->length;
            }
        }
    } else {  /* text beyond ASCII (a unit such as "°"): str.join does the widening */
        PyObject *parts = PyList_New(2 * slots + 1);
        if (parts == NULL)
            goto done;
        for (Py_ssize_t i = 0; i <= slots; i++) {
            PyObject *literal = PyTuple_GET_ITEM(literals, i);
            Py_INCREF(literal);
            PyList_SET_ITEM(parts, 2 * i, literal);
            if (i < slots) {
                PyObject *text = slot_str(&texts[i]);
                if (text == NULL) {
                    Py_DECREF(parts);
                    goto done;
                }
                PyList_SET_ITEM(parts, 2 * i + 1, text);
            }
        }
        PyObject *empty = PyUnicode_New(0, 0);
        if (empty != NULL)
            result = PyUnicode_Join(empty, parts);
        Py_XDECREF(empty);
        Py_DECREF(parts);
    }
done:
    for (Py_ssize_t i = 0; i < made; i++)
        Py_XDECREF(texts[i].text);
    if (texts != on_stack)
        PyMem_Free(texts);
    return result;
}

static PyMethodDef methods[] = {
    {"take_frames", take_frames, METH_VARARGS,
     "take_frames(buffer, pos, base, max_length, events) -> int\n\n"
     "Append a Frame for each clean packet from buffer[pos:] on; return where the run ends."},
    {"count_frames", count_frames, METH_VARARGS,
     "count_frames(buffer, pos, base, max_length, events, state) -> int\n\n"
     "Count the common clean packets from buffer[pos:] on into state (see dxlcli.capture.counting); build the rest as take_frames."},
    {"configure_counting", configure_counting, METH_VARARGS,
     "configure_counting(reply_kinds, is_read, sync_read_code, ping_code): the tables count_frames implies replies from."},
    {"configure", configure, METH_VARARGS,
     "configure(Frame, InstructionPacket, StatusPacket, unstuff): the classes and function to build with."},
    {"fill_template", (PyCFunction)(void (*)(void))fill_template, METH_FASTCALL,
     "fill_template(literals, indices, values) -> str\n\n"
     "literals[0] + text(values[indices[0]]) + literals[1] + ...: a template's filling (dxlcli.capture.shapes);\n"
     "text is str(), but bytes are shown as bytes.hex(' ').upper() shows them; an index (i, start, stop)\n"
     "shows values[i][start:stop] of bytes."},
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
