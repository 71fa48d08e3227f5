"""BLEND / ADD texenv model (hypothesis), on top of model.py (copied from glff research)."""
import numpy as np
from model import *

def sat(x):
    return F(min(max(F(x), F(0)), F(1)))

def texenv_ba(mode, fmt, tex, col, envc, variant=None):
    """Returns the float32 fragment colour (before output conversion)."""
    t = [F(x) for x in tex]; p = [F(x) for x in col]; C = [F(x) for x in envc]
    out = list(p)
    one = F(1)
    def interp(c, pp, tt):                     # INTERPOLATE(arg0=C, arg1=prev, arg2=tex)
        if variant == 'fma1':
            return fma32(c, tt, F(pp * F(one - tt)))
        if variant == 'fma2':
            return fma32(pp, F(one - tt), F(c * tt))
        if variant == 'lerp':
            return F(pp + F(tt * F(c - pp)))
        return F(F(c * tt) + F(pp * F(one - tt)))
    def add(a, b):
        if variant == 'noclampadd':
            return F(a + b)
        return sat(F(a + b))
    if mode == GL_BLEND:
        if fmt != GL_ALPHA:
            out[0:3] = [interp(C[k], p[k], t[k]) for k in range(3)]
        if fmt in (GL_RGBA, GL_ALPHA, GL_LUMINANCE_ALPHA):
            out[3] = F(t[3] * p[3])
        elif fmt == GL_INTENSITY:
            out[3] = interp(C[3], p[3], t[3])
    elif mode == GL_ADD:
        if fmt != GL_ALPHA:
            out[0:3] = [add(t[k], p[k]) for k in range(3)]
        if fmt in (GL_RGBA, GL_ALPHA, GL_LUMINANCE_ALPHA):
            out[3] = F(t[3] * p[3])
        elif fmt == GL_INTENSITY:
            out[3] = add(t[3], p[3])
    else:
        raise NotImplementedError
    return out

def to_u8(out):
    return tuple(f_to_u8(x) for x in out)

def border_for(fmt, b):
    """Border colour as the sampler sees it: measured = st_translate_color by base format."""
    r, g, bl, a = b
    return {GL_RGBA: (r, g, bl, a), GL_RGB: (r, g, bl, 1.0), GL_LUMINANCE: (r, r, r, 1.0),
            GL_ALPHA: (0.0, 0.0, 0.0, a), GL_INTENSITY: (r, r, r, r),
            GL_LUMINANCE_ALPHA: (r, r, r, a)}[fmt]
