# task: visual_manipulation
# expect: line 3: SyntaxError: expected ':'
def main()
    image = GetObsImage(obs)
    return image
