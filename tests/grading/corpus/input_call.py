# useful_range waits for keyboard input: there is none.
def useful_range(f, d, lp_per_mm):
    return float(input("which range? "))
