#!/usr/bin/env python3
"""Damages a MAT v5 container in one precise way, for the bad-input tests (bad_input_*.sh).

    matedit.py IN OUT OP [ARGS...]
    matedit.py --batch          (jobs "IN OUT OP ARGS..." one a line on stdin)

OPs (NAME is a variable; INDEX is 0-based into the stored data, column-major):
    version HEX            header version field (bytes 124-125), e.g. 0200
    magic                  endian indicator (bytes 126-127) -> 'XX'
    dims NAME R C          new dimensions, data untouched (the sizes then disagree)
    resize NAME R C        new dimensions and data: the first R*C values (repeated if short)
    set NAME INDEX VALUE   one stored value (dense, or a sparse one's nonzeros): nan, inf, 1e300;
                           an integer for an integer variable
    ir NAME INDEX VALUE    one 0-based row index of a sparse variable
    jc NAME INDEX VALUE    one column pointer of a sparse variable
    text NAME STRING       a char variable's text (UTF-16, 1xN)
    drop NAME              remove the variable
    swapkind KIND          shorthand for `text kind KIND`
    boundaries             print the byte offset where each variable ends (OUT unused)
    foreign                OUT is a plain MAT-file of another program (IN unread): a 3x3
                           double 'a' and a char 'note', no eulerwheel kind

It parses the file itself (not scipy) so that it can write what scipy would refuse to:
indices out of range, dimensions that disagree with the data.
"""
import struct
import sys
import zlib

miINT8, miUINT8, miINT16, miUINT16, miINT32, miUINT32 = 1, 2, 3, 4, 5, 6
miDOUBLE, miINT64, miUINT64, miMATRIX, miCOMPRESSED, miUTF16 = 9, 12, 13, 14, 15, 17
mxSPARSE, mxCHAR, mxDOUBLE = 5, 4, 6
FMT = {miINT8: 'b', miUINT8: 'B', miINT16: 'h', miUINT16: 'H', miINT32: 'i', miUINT32: 'I',
       miDOUBLE: 'd', miINT64: 'q', miUINT64: 'Q', miUTF16: 'H'}


def die(msg):
    sys.exit('matedit: ' + msg)


def elements(buf):
    """(type, payload) of each data element in buf, small-element format included."""
    out, k = [], 0
    while k + 8 <= len(buf):
        t, n = struct.unpack_from('<II', buf, k)
        if t >> 16:  # small data element: n bytes (<= 4) inside the tag
            out.append((t & 0xFFFF, bytes(buf[k + 4:k + 4 + (t >> 16)])))
            k += 8
            continue
        out.append((t, bytes(buf[k + 8:k + 8 + n])))
        k += 8 + n + (-n % 8)
    return out


def element(t, payload):
    return struct.pack('<II', t, len(payload)) + payload + b'\0' * (-len(payload) % 8)


class Var:
    def __init__(self, payload):
        self.sub = [list(e) for e in elements(payload)]
        flags = struct.unpack('<2I', self.sub[0][1])
        self.cls = flags[0] & 0xFF
        self.name = self.sub[2][1].decode()

    def values(self, i):
        t, p = self.sub[i]
        f = FMT[t]
        return t, list(struct.unpack('<%d%s' % (len(p) // struct.calcsize(f), f), p))

    def put(self, i, t, vals):
        self.sub[i] = [t, struct.pack('<%d%s' % (len(vals), FMT[t]), *vals)]

    def set_dims(self, r, c):
        self.put(1, miINT32, [r, c])

    def data_index(self, what):
        if self.cls == mxSPARSE:
            return {'ir': 3, 'jc': 4, 'pr': 5}[what]
        if what != 'pr':
            die(self.name + ' is not sparse')
        return 3

    def bytes(self):
        return element(miMATRIX, b''.join(element(t, p) for t, p in self.sub))


def write_foreign(dst):
    def matrix(name, cls, dims, data):
        flags = element(miUINT32, struct.pack('<2I', cls, 0))
        return element(miMATRIX, flags + element(miINT32, struct.pack('<2i', *dims)) +
                       element(miINT8, name.encode()) + data)
    head = b'MATLAB 5.0 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024'.ljust(116)
    head += b'\0' * 8 + struct.pack('<H', 0x0100) + b'IM'
    a = matrix('a', mxDOUBLE, (3, 3), element(miDOUBLE, struct.pack('<9d', *[float(i == j) for i in range(3)
                                                                              for j in range(3)])))
    note = 'identity'
    b = matrix('note', mxCHAR, (1, len(note)), element(miUTF16, note.encode('utf-16-le')))
    with open(dst, 'wb') as f:
        f.write(head + a + b)


def main(argv):
    if len(argv) < 4:
        die(__doc__)
    src, dst, op, args = argv[1], argv[2], argv[3], argv[4:]
    if op == 'foreign':
        write_foreign(dst)
        return
    data = open(src, 'rb').read()
    if op == 'boundaries':
        k = 128
        while k + 8 <= len(data):
            t, n = struct.unpack_from('<II', data, k)
            k += 8 + n + (-n % 8)
            print(k)
        return
    head, body = bytearray(data[:128]), data[128:]
    top = []
    for t, p in elements(body):
        if t == miCOMPRESSED:
            inner = elements(zlib.decompress(p))
            t, p = inner[0]
        if t != miMATRIX:
            die('top-level element of type %d' % t)
        top.append(Var(p))
    by_name = {v.name: v for v in top}

    def var(name):
        if name not in by_name:
            die('no variable %s in %s' % (name, src))
        return by_name[name]

    if op == 'swapkind':
        op, args = 'text', ['kind'] + args
    if op == 'version':
        head[124:126] = struct.pack('<H', int(args[0], 16))
    elif op == 'magic':
        head[126:128] = b'XX'
    elif op == 'dims':
        var(args[0]).set_dims(int(args[1]), int(args[2]))
    elif op == 'resize':
        v = var(args[0])
        r, c = int(args[1]), int(args[2])
        if v.cls == mxSPARSE or v.cls == mxCHAR:
            die('resize takes a dense numeric variable')
        t, vals = v.values(3)
        v.put(3, t, [vals[k % len(vals)] for k in range(r * c)])
        v.set_dims(r, c)
    elif op in ('set', 'ir', 'jc'):
        v = var(args[0])
        i = v.data_index('pr' if op == 'set' else op)
        t, vals = v.values(i)
        k = int(args[1])
        if k >= len(vals):
            die('%s has %d stored values' % (v.name, len(vals)))
        vals[k] = float(args[2]) if op == 'set' and t in (miDOUBLE,) else int(args[2])
        v.put(i, t, vals)
    elif op == 'text':
        v = var(args[0])
        units = list(args[1].encode('utf-16-le'))
        v.sub[3] = [miUTF16, bytes(units)]
        v.set_dims(1, len(units) // 2)
    elif op == 'drop':
        top.remove(var(args[0]))
    else:
        die('unknown operation ' + op)
    with open(dst, 'wb') as f:
        f.write(bytes(head) + b''.join(v.bytes() for v in top))


if __name__ == '__main__':
    if sys.argv[1:] == ['--batch']:
        # One job per line on stdin, "IN OUT OP ARGS...": one interpreter for many files.
        for line in sys.stdin:
            if line.strip():
                main(['matedit.py'] + line.split())
    else:
        main(sys.argv)
