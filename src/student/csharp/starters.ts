/**
 * The C# starters: the worksheet's Unity scripts (PongBall.cs, Wall2D.cs, Ball2D.cs, Table2D.cs)
 * with the lines to complete marked `// TODO`. Each compiles and runs as it is (so the checks
 * can say what is missing) and fails its cases until it is completed. A student may instead
 * paste the script from their own Unity project: the fields the checks set are named in each.
 */
import type { Exercise } from '../exercises';

const PONG_FIELDS = `    public float Radius = 0.25f;
    public Vector2 Velocity;
    // The field's walls: the ball bounces between these two y values.
    public float TopBoundary = 4.5f;
    public float BottomBoundary = -4.5f;`;

const WALL_FIELDS = `    public Transform top;
    public Transform bottom;
    public Vector2 wallVec;
    public Vector2 center;
    public Vector2 normalVec;`;

export const CSHARP_STARTERS: Readonly<Record<Exercise, string>> = {
  boundary: `using UnityEngine;

// PongBall.cs — Part 2, Question 3
public class PongBall : MonoBehaviour
{
${PONG_FIELDS}

    void FixedUpdate()
    {
        // Move the ball by its velocity
        transform.position += (Vector3)(Velocity * Time.fixedDeltaTime);

        // Handle collisions with the boundary
        HandleBoundaryCollision();
    }

    void HandleBoundaryCollision()
    {
        Vector2 position = transform.position;

        // TODO Question 3a: check the top boundary
        // (if the ball's edge has reached the top wall: put it back inside and bounce it)


        // TODO: check the bottom boundary


        // The left and right edges are the goals: leave the ball alone there.

        transform.position = position;
    }
}
`,
  updateOrder: `using UnityEngine;

// PongBall.cs — Part 2, Question 3c
public class PongBall : MonoBehaviour
{
${PONG_FIELDS}

    void FixedUpdate()
    {
        // Move the ball by its velocity
        MoveBall();

        // Handle collisions with the boundary  <-- the highlighted code
        HandleBoundaryCollision();

        // TODO Question 3c: move the highlighted code to the *top* of the function.
        // What happens? A bug! Run the checks, then play it, and explain why.
    }

    // The checks supply these two (they watch the order FixedUpdate calls them in).
    void MoveBall()
    {
        transform.position += (Vector3)(Velocity * Time.fixedDeltaTime);
    }

    void HandleBoundaryCollision()
    {
    }
}
`,
  wallVector: `using UnityEngine;

// Wall2D.cs — Part 3, Question 4
public class Wall2D : MonoBehaviour
{
${WALL_FIELDS}

    void Start()
    {
        // TODO Question 4: wallVec, the vector from the bottom of the wall to the top
        // wallVec = ...

        // and the centre of the wall
        // center = ...
    }
}
`,
  normalVector: `using UnityEngine;

// Wall2D.cs — Part 3, Question 4
public class Wall2D : MonoBehaviour
{
${WALL_FIELDS}

    void Start()
    {
        wallVec = top.position - bottom.position;
        center = (top.position + bottom.position) / 2;

        // TODO Question 4: normalVec, the normalised perpendicular vector to the wall
        // (Vector2.Perpendicular and .normalized)
        // normalVec = ...
    }
}
`,
  isColliding: `using UnityEngine;

// Ball2D.cs — Part 3, Question 4
public class Ball2D : MonoBehaviour
{
    public float Radius = 0.5f;
    public Vector2 Velocity;

    public bool IsCollidingWith(Wall2D other)
    {
        Vector2 position = transform.position;

        // TODO Question 4: is the ball touching or overlapping the wall?
        // other.normalVec, other.center, other.top and other.bottom are set (Wall2D.Start ran).

        return false;
    }
}
`,
  response: `using UnityEngine;

// Table2D.cs — Part 4, Question 5
public class Table2D : MonoBehaviour
{
    public Ball2D white_ball;
    public Wall2D wall;

    void Update()
    {
        if (white_ball.IsCollidingWith(wall))
        {
            Debug.Log("Collision detected");
            Vector2 vi = white_ball.Velocity;

            // TODO Question 5
            // 1. Find the perpendicular vector to the wall, perp
            // 2. Normalise the perpendicular vector, n
            // 3. Project (Proj) the negative of the ball's velocity (-vi) onto n
            // 4. Set the ball's post-collision velocity (vf) to 2 * P + vi
            Vector2 vf = vi;

            white_ball.Velocity = vf;
        }
    }
}
`,
};
