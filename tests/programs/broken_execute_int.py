# task: visual_manipulation
# expect: line 4: TypeError: RobotExecution() argument 'action' must be Action or a list of Actions, not int
def main():
    return RobotExecution(action=5)
