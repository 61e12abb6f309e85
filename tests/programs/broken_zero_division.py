# task: rotate
# expect: line 5: ZeroDivisionError: division by zero
def main():
    steps = 0
    angle = 90 / steps
    return angle
