import os
import sys

# The built package (build/python) when run from ctest, which sets OCP_GROUP_PYTHON_DIR.
if os.environ.get("OCP_GROUP_PYTHON_DIR"):
    sys.path.insert(0, os.environ["OCP_GROUP_PYTHON_DIR"])
