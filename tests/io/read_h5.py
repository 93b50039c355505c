"""Describe an HDF5 file with h5py as JSON: every dataset (shape, dtype, values when small)
and every attribute, by path. Usage: /usr/bin/python3 read_h5.py FILE.h5"""
import json
import sys

import h5py
import numpy as np


def plain(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray):
        return [plain(x) for x in v.tolist()]
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    return v


def main(path):
    out = {"datasets": {}, "attributes": {}}

    def attrs(name, obj):
        for k, v in obj.attrs.items():
            out["attributes"]["/" + name.lstrip("/") + "@" + k if name else "/@" + k] = plain(v)

    with h5py.File(path, "r") as f:
        attrs("", f)

        def visit(name, obj):
            attrs(name, obj)
            if isinstance(obj, h5py.Dataset):
                d = {"shape": list(obj.shape), "dtype": obj.dtype.str}
                if obj.size <= 10000:
                    d["values"] = plain(obj[()])
                out["datasets"]["/" + name] = d

        f.visititems(visit)
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1])
