# Run the project's Python tests inside YADE:  yade -n -x tests/python/run.py [name-pattern ...]
# Discovers tests/python/test_*.py, runs them with unittest, prints "N passed, N failed" and
# exits non-zero on any failure or error.
import os
import sys
import unittest

# Under yade -x, __file__ names YADE's launcher; the script is argv[0].
here = os.path.dirname(os.path.abspath(sys.argv[0]))
sys.path.insert(0, here)
patterns = [a for a in sys.argv[1:] if not a.startswith('-')]
loader = unittest.TestLoader()
suite = unittest.TestSuite()
importErrors = []
for name in sorted(os.listdir(here)):
    if name.startswith('test_') and name.endswith('.py'):
        module = name[:-3]
        if patterns and not any(p in module for p in patterns):
            continue
        try:
            suite.addTests(loader.loadTestsFromName(module))
        except Exception:  # a module that does not import is a failure, not a crash of the runner
            import traceback
            traceback.print_exc()
            importErrors.append(module)
result = unittest.TextTestRunner(verbosity=2, stream=sys.stdout).run(suite)
failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses) + len(importErrors)
passed = result.testsRun - (failed - len(importErrors)) - len(result.skipped)
print('python: %d passed, %d failed, %d skipped' % (passed, failed, len(result.skipped)))
sys.stdout.flush()
sys.exit(0 if failed == 0 and result.testsRun > 0 else 1)
