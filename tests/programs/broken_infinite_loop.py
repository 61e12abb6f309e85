# task: visual_manipulation
# expect: line 5: ResourceError: step limit 1000000 exceeded
def main():
    count = 0
    while True:
        count += 1
