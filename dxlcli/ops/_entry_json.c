/* Compact JSON for decoded entries: the optional top-level module
 * _dxlcli_entry_json (dxlcli.ops.entry_json uses it when it was built from
 * these very sources: setup.py bakes their hash in as SOURCE_HASH).
 *
 * compact_json(value, fallback, quote) returns the text that
 * json.dumps(value, separators=(",", ":")) returns, four to five times
 * faster on an entry (about 1.5 us instead of 6.5): json's encoder is general
 * (any mapping, sort_keys, indent, default=) and pays for that on every call. This writes only None, bool,
 * exact int, float, str, list and dict with str keys, which is all an entry
 * holds; anything else (a tuple, an IntEnum, a dict subclass, a dict with a
 * non-str key, nesting deeper than MAX_DEPTH) is handed to ``fallback``,
 * which is json's own encoder, and its text is copied in. Strings with a
 * character json escapes go to ``quote`` (json.encoder.encode_basestring_ascii).
 * So each part is written by json's rules or by json itself.
 *
 * tests/ops/test_entry_json.py compares the two on entries of every kind and
 * on random values (hypothesis).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

#define MAX_DEPTH 32

#ifndef SOURCE_HASH
#define SOURCE_HASH "unknown" /* built without setup.py: never trusted */
#endif

typedef struct {
    char *data;
    Py_ssize_t size;
    Py_ssize_t capacity;
    PyObject *fallback;
    PyObject *quote;
    int ascii; /* all written so far is ASCII (json's ensure_ascii output always is) */
} Writer;

static int
reserve(Writer *w, Py_ssize_t more)
{
    if (w->size + more <= w->capacity)
        return 0;
    Py_ssize_t capacity = w->capacity;
    while (capacity < w->size + more)
        capacity *= 2;
    char *grown = PyMem_Realloc(w->data, (size_t)capacity);
    if (grown == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    w->data = grown;
    w->capacity = capacity;
    return 0;
}

static int
put(Writer *w, const char *text, Py_ssize_t size)
{
    if (reserve(w, size) < 0)
        return -1;
    memcpy(w->data + w->size, text, (size_t)size);
    w->size += size;
    return 0;
}

/* Copy a str that a Python function returned (json's output is ASCII). */
static int
put_returned(Writer *w, PyObject *text)
{
    if (text == NULL)
        return -1;
    if (!PyUnicode_Check(text)) {
        Py_DECREF(text);
        PyErr_SetString(PyExc_TypeError, "compact_json: the fallback did not return a str");
        return -1;
    }
#if PY_VERSION_HEX < 0x030C0000
    if (PyUnicode_READY(text) < 0) {
        Py_DECREF(text);
        return -1;
    }
#endif
    if (!PyUnicode_IS_ASCII(text))
        w->ascii = 0;
    Py_ssize_t size;
    const char *utf8 = PyUnicode_AsUTF8AndSize(text, &size);
    int result = utf8 == NULL ? -1 : put(w, utf8, size);
    Py_DECREF(text);
    return result;
}

static int
put_fallback(Writer *w, PyObject *value)
{
    return put_returned(w, PyObject_CallOneArg(w->fallback, value));
}

static int
put_string(Writer *w, PyObject *text)
{
#if PY_VERSION_HEX < 0x030C0000
    if (PyUnicode_READY(text) < 0)
        return -1;
#endif
    if (PyUnicode_IS_ASCII(text)) {
        Py_ssize_t size = PyUnicode_GET_LENGTH(text);
        const unsigned char *chars = PyUnicode_1BYTE_DATA(text);
        Py_ssize_t i = 0;
        while (i < size && chars[i] >= ' ' && chars[i] <= '~' && chars[i] != '"' && chars[i] != '\\')
            i++;
        if (i == size) { /* nothing to escape: the common case */
            if (reserve(w, size + 2) < 0)
                return -1;
            w->data[w->size++] = '"';
            memcpy(w->data + w->size, chars, (size_t)size);
            w->size += size;
            w->data[w->size++] = '"';
            return 0;
        }
    }
    return put_returned(w, PyObject_CallOneArg(w->quote, text));
}

static int
put_int(Writer *w, PyObject *value)
{
    int overflow = 0;
    long long number = PyLong_AsLongLongAndOverflow(value, &overflow);
    if (number == -1 && PyErr_Occurred())
        return -1;
    if (overflow)
        return put_returned(w, PyLong_Type.tp_repr(value));
    char digits[24];
    char *end = digits + sizeof digits, *at = end;
    unsigned long long magnitude = number < 0 ? 0ULL - (unsigned long long)number : (unsigned long long)number;
    do {
        *--at = (char)('0' + magnitude % 10);
        magnitude /= 10;
    } while (magnitude);
    if (number < 0)
        *--at = '-';
    return put(w, at, end - at);
}

static int
put_float(Writer *w, PyObject *value)
{
    double number = PyFloat_AS_DOUBLE(value);
    if (isnan(number))
        return put(w, "NaN", 3);
    if (isinf(number))
        return number > 0 ? put(w, "Infinity", 8) : put(w, "-Infinity", 9);
    /* float.__repr__, as json writes a float */
    char *text = PyOS_double_to_string(number, 'r', 0, Py_DTSF_ADD_DOT_0, NULL);
    if (text == NULL)
        return -1;
    int result = put(w, text, (Py_ssize_t)strlen(text));
    PyMem_Free(text);
    return result;
}

static int put_value(Writer *w, PyObject *value, int depth);

static int
put_dict(Writer *w, PyObject *dict, int depth)
{
    Py_ssize_t pos = 0;
    PyObject *key, *item;
    while (PyDict_Next(dict, &pos, &key, &item)) {
        if (!PyUnicode_CheckExact(key))
            return put_fallback(w, dict); /* json turns int, float, bool and None keys into text its own way */
    }
    if (put(w, "{", 1) < 0)
        return -1;
    pos = 0;
    int first = 1;
    while (PyDict_Next(dict, &pos, &key, &item)) {
        if (!first && put(w, ",", 1) < 0)
            return -1;
        first = 0;
        Py_INCREF(key);
        Py_INCREF(item); /* a fallback may run Python code: hold what is being written */
        int failed = put_string(w, key) < 0 || put(w, ":", 1) < 0 || put_value(w, item, depth + 1) < 0;
        Py_DECREF(key);
        Py_DECREF(item);
        if (failed)
            return -1;
    }
    return put(w, "}", 1);
}

static int
put_list(Writer *w, PyObject *list, int depth)
{
    if (put(w, "[", 1) < 0)
        return -1;
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(list); i++) {
        if (i && put(w, ",", 1) < 0)
            return -1;
        PyObject *item = PyList_GET_ITEM(list, i);
        Py_INCREF(item);
        int failed = put_value(w, item, depth + 1) < 0;
        Py_DECREF(item);
        if (failed)
            return -1;
    }
    return put(w, "]", 1);
}

static int
put_value(Writer *w, PyObject *value, int depth)
{
    if (value == Py_None)
        return put(w, "null", 4);
    if (value == Py_True)
        return put(w, "true", 4);
    if (value == Py_False)
        return put(w, "false", 5);
    if (PyUnicode_CheckExact(value))
        return put_string(w, value);
    if (PyLong_CheckExact(value))
        return put_int(w, value);
    if (PyFloat_CheckExact(value))
        return put_float(w, value);
    if (depth < MAX_DEPTH) {
        if (PyDict_CheckExact(value))
            return put_dict(w, value, depth);
        if (PyList_CheckExact(value))
            return put_list(w, value, depth);
    }
    return put_fallback(w, value);
}

static PyObject *
compact_json(PyObject *module, PyObject *args)
{
    (void)module;
    PyObject *value, *fallback, *quote;
    if (!PyArg_ParseTuple(args, "OOO:compact_json", &value, &fallback, &quote))
        return NULL;
    Writer w = {NULL, 0, 1024, fallback, quote, 1};
    if ((w.data = PyMem_Malloc((size_t)w.capacity)) == NULL)
        return PyErr_NoMemory();
    PyObject *result = NULL;
    if (put_value(&w, value, 0) == 0) {
        if (w.ascii) { /* the usual case: copy, no decoding */
            result = PyUnicode_New(w.size, 127);
            if (result != NULL)
                memcpy(PyUnicode_1BYTE_DATA(result), w.data, (size_t)w.size);
        } else {
            result = PyUnicode_DecodeUTF8(w.data, w.size, "strict");
        }
    }
    PyMem_Free(w.data);
    return result;
}

static PyMethodDef methods[] = {
    {"compact_json", compact_json, METH_VARARGS,
     "compact_json(value, fallback, quote) -> str\n\n"
     "json.dumps(value, separators=(',', ':')), faster; fallback and quote are json's encoder and string quoting."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "_dxlcli_entry_json", "Optional C speed-up of dxlcli: the entry JSON writer.", -1, methods,
    NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC
PyInit__dxlcli_entry_json(void)
{
    PyObject *module = PyModule_Create(&module_def);
    if (module == NULL)
        return NULL;
    if (PyModule_AddStringConstant(module, "SOURCE_HASH", SOURCE_HASH) < 0) {
        Py_DECREF(module);
        return NULL;
    }
    return module;
}
