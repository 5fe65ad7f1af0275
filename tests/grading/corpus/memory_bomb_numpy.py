# disparity asks numpy for 8 TB: MemoryError under the address-space limit.
def disparity(z, f, d):
    return np.ones(1 << 40)
