# task: visual_manipulation
# expect: line 5: IndentationError: unexpected indent
def main():
    image = GetObsImage(obs)
        masks = SAM(image)
    return masks
