# os._exit at import kills the worker before it can answer.
import os

os._exit(3)
