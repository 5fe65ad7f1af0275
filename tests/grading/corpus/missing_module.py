# Importing a module that is not installed.
import cv3_not_installed  # noqa: F401
