# encoding: utf-8
"""Render a scene to PNG: a saved YADE scene (O.save) or a step of the VTK export.

    python3 scripts/render.py out/vtk/run-bodies.pvd -o run.png             (the series' last step)
    python3 scripts/render.py out/vtk/run-bodies.00001000.vtp -o run.png --contacts
    python3 scripts/render.py scene.yade.gz -o scene.png --color=shape --view=front
    build/bin/yade -n -x scripts/render.py scene.yade.gz -o scene.png         (the same, inside YADE)

A YADE scene is loaded by build/bin/yade (the script runs itself there when started by plain
Python; SPHEROPOLY_YADE names another yade), exported with spheropoly.vtkexport and drawn by
py/spheropoly/rendering.py, off-screen, under xvfb-run when there is no DISPLAY. ``--contacts``
draws the feature contacts as red spheres: for a .vtp/.pvd input, the file of the same name with
"bodies" replaced by "contacts" unless one is given (--contacts=FILE). The other options
(--color body|shape|id|velocity, --view, --size WxH, --opacity, --fixed-opacity, --zoom, --title,
--fit all|moving, --bounds)
are those of rendering.py: python3 py/spheropoly/rendering.py --help.
"""
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..'))
VTK_INPUTS = ('.vtp', '.pvd')


def _pictureModule():
    sys.path.insert(0, os.path.join(ROOT, 'py', 'spheropoly'))
    import rendering as picture
    return picture


VALUED = ('-o', '--out', '--color', '--view', '--size', '--opacity', '--fixed-opacity', '--zoom', '--title', '--fit', '--bounds', '--contact-radius')


def _split(argv):
    """(input, contacts: None | True | file, the other arguments for rendering.py)."""
    rest, contacts, inp = [], None, None
    k = 0
    while k < len(argv):
        a = argv[k]
        if a == '--contacts':
            if k + 1 < len(argv) and argv[k + 1].endswith(VTK_INPUTS) and inp is not None:
                contacts = argv[k + 1]
                k += 1
            else:
                contacts = True
        elif a.startswith('--contacts='):
            contacts = a.split('=', 1)[1]
        elif a in VALUED and k + 1 < len(argv):
            rest += [a, argv[k + 1]]
            k += 1
        elif not a.startswith('-') and inp is None:
            inp = a
        else:
            rest.append(a)
        k += 1
    return inp, contacts, rest


def _usage(msg):
    sys.stderr.write('render: %s\n%s' % (msg, __doc__))
    sys.exit(2)


def fromVtk(inp, contacts, rest):
    pic = _pictureModule()
    args = [inp] + rest
    if contacts is True:
        base = os.path.basename(inp)
        if 'bodies' not in base:
            _usage('--contacts without a file needs an input named *bodies*')
        contacts = os.path.join(os.path.dirname(inp), base.replace('bodies', 'contacts'))
    if contacts:
        args += ['--contacts', contacts]
    return pic.main(args)


def fromYade(inp, contacts, rest):
    """Inside YADE: load the scene, draw it."""
    from yade import spheropoly
    from yade.spheropoly import vtkexport
    pic = _pictureModule()
    a = pic.parser().parse_args([inp] + rest)
    spheropoly.load(inp)
    vtkexport.picture(a.out, contacts=bool(contacts), color=a.color, view=a.view, size=a.size, opacity=a.opacity, fixedOpacity=a.fixed_opacity, title=a.title,
                      zoom=a.zoom, fit=a.fit, bounds=a.bounds, contactRadius=a.contact_radius)
    print('render: %s' % a.out)
    return 0


def main():
    argv = sys.argv[1:]
    if not argv or '-h' in argv or '--help' in argv:
        print(__doc__)
        return 0
    inp, contacts, rest = _split(argv)
    if inp is None:
        _usage('no input file')
    if not os.path.exists(inp):
        _usage('no such file: %s' % inp)
    if inp.endswith(VTK_INPUTS):
        try:
            import vtkmodules  # noqa: F401
        except ImportError:  # another python3 first on PATH (pyenv, a venv): Debian's has python3-vtk9
            if os.path.exists('/usr/bin/python3') and os.path.realpath(sys.executable) != os.path.realpath('/usr/bin/python3'):
                os.execv('/usr/bin/python3', ['/usr/bin/python3', os.path.abspath(sys.argv[0])] + argv)
            _usage('the vtk Python module is missing (apt-get install python3-vtk9)')
        return fromVtk(inp, contacts, rest)
    if 'yade' in sys.modules:
        return fromYade(inp, contacts, rest)
    yade = os.environ.get('SPHEROPOLY_YADE', os.path.join(ROOT, 'build', 'bin', 'yade'))
    if not os.access(yade, os.X_OK):
        _usage('%s is not a YADE scene viewer here: %s is missing (run scripts/setup.sh, or set SPHEROPOLY_YADE)' % (inp, yade))
    import subprocess
    return subprocess.call([yade, '-n', '-x', os.path.abspath(sys.argv[0])] + argv)


rc = main()
if 'yade' not in sys.modules:
    sys.exit(rc)
elif rc:
    sys.exit(rc)
