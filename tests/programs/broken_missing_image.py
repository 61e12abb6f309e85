# task: visual_manipulation
# expect: line 4: TypeError: SAM() missing 1 required positional argument: 'image'
def main():
    masks = SAM()
    return masks
